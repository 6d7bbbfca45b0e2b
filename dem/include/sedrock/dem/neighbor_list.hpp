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

/// What a listed pair is at this step (NeighborList::touching): the pair loop dispatches on it.
namespace pair_kind {
enum : unsigned char {
  Apart = 0,          ///< not touching: its history is void (a new contact starts from zero)
  Contact = 1,        ///< touching, under the contact law; its history in NeighborList::shear
  Bonded = 2,         ///< an intact bond (index in bond_of), evaluated whatever the distance; history in the BondList
  CementContact = 3,  ///< a broken or pending cement bond's contact beyond its force-free overlap; history in the BondList
};
}  // namespace pair_kind

class NeighborList {
 public:
  double skin = 0;                 ///< extra distance beyond contact kept in the list
  std::vector<int> offsets;        ///< size N+1
  std::vector<int> partners;       ///< j for each pair
  std::vector<Vec3> shear;         ///< tangential history per pair, in the i -> j frame
  /// Each pair's kind (pair_kind): `shear` is valid only for a Contact. A byte per pair keeps the
  /// loop over apart pairs from streaming through the history array.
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
