// Coalescence of micro-cracks (Sec. IV, Fig. 17 text: "when approximately 2.5% of the bonds are
// broken, micro-cracks start to interact and coalesce"), measured on the cracks themselves: two
// broken bonds touch when they share a grain, a cluster is a set of cracks linked by touching,
// and the largest cluster is followed against the broken fraction beside the largest cluster of
// the same number of bonds drawn at random from the specimen's bonds (the "randomly distributed"
// cracks the paper describes before coalescence).
#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace sedrock::analysis {

/// Grains of one bond (or broken bond): any two ids.
using GrainPair = std::pair<std::int64_t, std::int64_t>;

/// @brief Cracks in the largest cluster of `cracks` (linked when they share a grain).
long largest_crack_cluster(const std::vector<GrainPair>& cracks);

/// One state of the coalescence curve.
struct ClusterPoint {
  double broken_fraction = 0;  ///< cracks / bonds
  long cracks = 0;
  double strain = 0;           ///< axial strain of the last crack of the state
  long largest = 0;            ///< largest cluster of the record's first `cracks` cracks
  double null_median = 0;      ///< of the largest cluster of `cracks` bonds drawn at random
  long null_max = 0;           ///< the largest over the draws
};

/// @brief The curve at broken fractions step, 2·step, … up to the record's end: `cracks` in break
/// order with their axial strains, `bonds` every bond at the start of loading (the null's draws,
/// `draws` per state, without replacement, from a 64-bit Mersenne twister seeded with `seed`).
/// Throws std::invalid_argument on mismatched lengths, fewer bonds than cracks, a step outside
/// (0, 1] or draws < 1.
std::vector<ClusterPoint> crack_cluster_curve(const std::vector<GrainPair>& cracks, const std::vector<double>& strains,
                                              const std::vector<GrainPair>& bonds, double step, int draws,
                                              std::uint64_t seed);

/// @brief The onset of coalescence: the first state from which on the largest cluster exceeds
/// every draw of the null (null_max) at every later state; nullopt if the record never gets there.
std::optional<std::size_t> coalescence_onset(const std::vector<ClusterPoint>& curve);

}  // namespace sedrock::analysis
