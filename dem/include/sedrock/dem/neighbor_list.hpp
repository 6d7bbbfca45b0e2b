// Verlet neighbour list with skin, built from a cell grid, in CSR form (one row per particle,
// partners j > i). Each listed pair carries its tangential-spring history; histories survive
// rebuilds and particle reordering because they are carried by the particles' stable tags.
// Every intact bond of a BondList is listed (at the front of its row, whatever the distance) and
// marked `touching = 2` with its bond index in `bond_of`: a bond in tension is never dropped.
#pragma once
#include <array>
#include <functional>
#include <vector>

#include "sedrock/dem/bonds.hpp"
#include "sedrock/dem/particles.hpp"

namespace sedrock::dem {

/// Periodic axes of a list build, in the particles' units: an axis `on` wraps positions into
/// [lo, lo + len) and lists pairs across the boundary with the image of the partner.
struct Periodicity {
  std::array<bool, 3> on{false, false, false};
  std::array<double, 3> lo{0, 0, 0}, len{0, 0, 0};
  bool any() const { return on[0] || on[1] || on[2]; }
  /// Shift of image code c (0..26; 13 = none) added to the partner's position.
  Vec3 shift(int c) const {
    return Vec3((c % 3 - 1) * len[0], ((c / 3) % 3 - 1) * len[1], (c / 9 - 1) * len[2]);
  }
};

class NeighborList {
 public:
  double skin = 0;                 ///< extra distance beyond contact kept in the list
  std::vector<int> offsets;        ///< size N+1
  std::vector<int> partners;       ///< j for each pair
  std::vector<Vec3> shear;         ///< tangential history per pair, in the i -> j frame
  /// 1 while the pair touches: `shear` is valid only then (a new contact starts from zero). A byte
  /// per pair keeps the loop over apart pairs from streaming through the history array.
  /// 2: an intact bond (index in `bond_of`; its history lives in the BondList); 3: a broken force-free
  /// bond, an ordinary contact on the overlap beyond its reference (history in the BondList too).
  std::vector<unsigned char> touching;
  std::vector<int> bond_of;        ///< per pair: bond index if bonded, else -1 (empty without bonds)
  /// Per pair, with periodic axes: the partner's image code (Periodicity::shift); empty otherwise.
  std::vector<unsigned char> image;
  std::vector<Vec3> ref_x;         ///< positions at the last build (System rebuilds when a grain moved > skin/2)
  long builds = 0;

  /// @brief Rebuild from scratch, carrying over non-zero histories (by tag). With `reorder`, the
  /// particles are first sorted by cell for memory locality; `on_permute(perm)` is then called so
  /// that the owner can permute its own per-particle arrays (new index k = old index perm[k]).
  /// With `bonds`, every intact bond is listed and mapped (see above). The pair search runs on up
  /// to `threads` OpenMP threads; the list is the same for every thread count.
  /// With `periodic`, positions are first wrapped into the period and pairs across the boundary
  /// are listed with their image (throws InputError if a period holds fewer than three cells).
  void build(Particles& p, int dimension, bool reorder,
             const std::function<void(const std::vector<int>&)>& on_permute = {},
             const BondList* bonds = nullptr, int threads = 1, const Periodicity& periodic = {});
  std::size_t pair_count() const { return partners.size(); }

 private:
  std::vector<int> cell_of_, cell_start_, cell_items_;
};

}  // namespace sedrock::dem
