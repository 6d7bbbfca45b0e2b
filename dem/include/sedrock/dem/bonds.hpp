// Contact bonds (paper Sec. IV): their own list, keyed by the grains' stable tags, so that a bond
// in tension (a pair apart) is never forgotten by the Verlet list, and so that bonds survive list
// rebuilds, spatial sorting, threads and checkpoints. The neighbour list maps each intact bond to
// the one listed pair that evaluates it (bond_law.hpp); the bond's own shear history lives here.
#pragma once
#include <cstdint>
#include <vector>

#include "sedrock/dem/bond_law.hpp"
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

/// Pending: a cement bond not yet cemented (its pair an ordinary contact on the overlap beyond its
/// force-free one) until System::cement_pending_bonds() makes it Intact at the present state.
enum class BondState : unsigned char { Intact = 0, BrokenTension = 1, BrokenShear = 2, Pending = 3 };

/// Structure of arrays, one entry per bond (solver units). tag_a < tag_b; `shear` is in the
/// frame from tag_a's grain to tag_b's.
struct BondList {
  std::vector<int> tag_a, tag_b;
  std::vector<BondConstants> constants;
  std::vector<Vec3> shear;           ///< the bond's spring displacement
  std::vector<Vec3> contact_shear;   ///< a cement bond's contact history (in the same frame)
  std::vector<unsigned char> state;  ///< BondState
  std::vector<long> break_step;      ///< step of the break, -1 while intact

  std::size_t size() const { return tag_a.size(); }
  bool intact(std::size_t b) const { return state[b] == static_cast<unsigned char>(BondState::Intact); }
  /// Evaluated through its own listed pair: intact, or (broken or pending) with a force-free
  /// contact overlap that its contact keeps (history in `contact_shear`).
  bool listed(std::size_t b) const { return intact(b) || constants[b].contact_ref > 0; }
  long count(BondState s) const {
    long c = 0;
    for (unsigned char v : state) c += v == static_cast<unsigned char>(s);
    return c;
  }
};

/// One broken bond, as the System reports it (SI): the micro-crack of the paper.
struct BondBreakEvent {
  int bond = -1;
  long step = 0;
  Vec3 point_m = Vec3::Zero();  ///< contact point (midway through the overlap or gap)
  Vec3 normal = Vec3::UnitX();  ///< unit line of centres, from tag_a's grain to tag_b's
  BondBreak mode = BondBreak::Tension;
};

/// Parameters of the seeded Gaussian strengths (Pa): means and standard deviations of the normal
/// (tensile) strength Sc and the shear strength Ss. Draws <= 0 are redrawn.
struct BondStrengths {
  double normal_mean_pa = 110e6, normal_sd_pa = 35e6;
  double shear_mean_pa = 130e6, shear_sd_pa = 20e6;
};

/// @brief Throws InputError naming the field on a negative or non-finite parameter or a mean <= 0.
void check_bond_strengths(const BondStrengths& strengths);

/// @brief Draw `n` (Sc, Ss) pairs from `strengths` with `seed` (portable draws, random.hpp).
/// `redraws` returns how many draws were <= 0 and redrawn. Throws InputError on negative or
/// non-finite parameters or a mean <= 0.
std::vector<std::pair<double, double>> draw_bond_strengths(const BondStrengths& strengths, std::uint64_t seed,
                                                           std::size_t n, long* redraws = nullptr);

}  // namespace sedrock::dem
