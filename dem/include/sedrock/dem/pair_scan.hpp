// The first pass of the pair loop over a block of rows (system_force_pass.hpp): which listed
// pairs touch, and each touching pair's d = x_j − x_i and |d|² for its ContactBatch. The vector
// form (AVX-512, chosen at run time) does the scalar form's operations in its order, so both give
// the same lists and the same bits.
#pragma once
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

/// What the scan reads and the list's pair kinds, which it updates.
struct PairScanInput {
  const int* offsets = nullptr;      ///< NeighborList::offsets
  const int* partners = nullptr;     ///< NeighborList::partners
  unsigned char* kinds = nullptr;    ///< NeighborList::touching (pair_kind), updated
  const Vec3* x = nullptr;           ///< positions (solver units)
  const double* r = nullptr;         ///< radii
  const unsigned char* image = nullptr;  ///< per pair, the partner's image code; null without periodic axes
  const Vec3* shifts = nullptr;      ///< the 27 image shifts (Periodicity::shift); null without periodic axes
  /// Where pair_scan_packs() says so: per grain (x, y, z, R), 4 doubles, 32-byte aligned; the
  /// vector form runs when it is set, the scalar form (from x and r) when it is null.
  const double* xr = nullptr;
};

/// Grain i's row of the packed table PairScanInput::xr: (x, y, z, R).
inline void pack_grain(double* xr, int i, const Vec3& x, double r) {
  double* q = xr + 4 * static_cast<long>(i);
  q[0] = x.x(), q[1] = x.y(), q[2] = x.z(), q[3] = r;
}

/// @brief Whether the vector form of scan_pair_rows runs here (AVX-512 in the CPU) for a system
/// with or without periodic axes: the caller then packs PairScanInput::xr.
bool pair_scan_packs(bool periodic);

/// Where the scan writes, each array with room for the block's listed pairs plus 8 (the vector
/// form stores whole vectors).
struct PairScanOutput {
  int* events = nullptr;        ///< the list slots of the block's touching pairs, bonds and cement contacts, in list order
  int* touching = nullptr;      ///< the list slots of its touching pairs (not bonds or cement contacts), in list order
  int* touching_row = nullptr;  ///< and each one's row
  int* touching_partner = nullptr;  ///< and each one's partner
  double *dx = nullptr, *dy = nullptr, *dz = nullptr, *d2 = nullptr;  ///< and its d = x_j − x_i (through the image) and |d|²
  int* row_end = nullptr;       ///< per row of the block, the end of its events
  int n_events = 0, n_touching = 0;
};

/// @brief Scan rows [i0, i1): a pair of kind Bonded or CementContact is an event, whatever the
/// distance; another pair touches when !(|d|² >= (R_i + R_j)²) (d = x_j − x_i through its image),
/// and is then an event and a touching pair; any other pair's kind becomes Apart (its history is
/// void). A touching pair keeps its kind: the caller marks a new one Contact and clears its
/// history.
void scan_pair_rows(const PairScanInput& in, int i0, int i1, PairScanOutput& out);

}  // namespace sedrock::dem
