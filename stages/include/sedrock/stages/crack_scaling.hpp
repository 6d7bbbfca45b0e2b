// Box counting over the widest range the specimen allows, and D over the scaling range that the
// local slopes show (issue 19, part 2): the check that sedrock-cracks' D (over a chosen range of
// about a decade, docs/cracks.md) measures a power law at all. Sizes from a quarter of the mean
// crack length to a fifth of the specimen's smallest extent by √2 (1.5 decades at CI scale, 1.8
// at full scale); at each state the counts, the local slopes, and the widest run of sizes whose
// local slopes all lie within a tolerance of the D fitted over it (analysis::find_scaling_range).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sedrock/analysis/fractal.hpp"
#include "sedrock/stages/crack_analysis.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::cracks {

/// The wide count's settings (config keys `scaling_*`, docs/config-reference.md).
struct ScalingOptions {
  bool enabled = true;                    ///< key `scaling`
  std::optional<double> box_min_m;        ///< default: a quarter of the mean crack length
  std::optional<double> box_max_m;        ///< default: a fifth of the specimen's smallest extent
  double factor = 1.4142135623730951;     ///< √2: two local slopes per factor of two
  double tolerance = 0.1;                 ///< every local slope within this of D over the range
  double min_decades = 0.6;               ///< a range spans at least this (a factor of 4)
};

/// @brief The wide series of box sizes, largest first. Throws InputError naming the key
/// ('scaling_box_min_m', 'scaling_box_max_m', 'scaling_box_factor', 'scaling_tolerance',
/// 'scaling_min_decades') on a bad setting or a range of fewer than three sizes.
std::vector<double> scaling_series(const Specimen& specimen, const dem::CrackRecord& record, const ScalingOptions& options);

/// One state counted over the wide series.
struct ScalingResult {
  std::vector<double> box_sizes_m;          ///< the wide series
  std::vector<double> counts;               ///< N(a) at each size (the options' offsets and statistic)
  std::vector<double> occupied_fraction;    ///< N over the grid's boxes
  std::vector<bool> usable;                 ///< N > 0 and at most half of the boxes occupied
  std::vector<std::optional<double>> local_slopes;  ///< between sizes k and k+1 (both N > 0)
  std::optional<analysis::ScalingRange> range;      ///< nullopt: the counts are no power law
  std::string note;                         ///< why there is no range
};

/// @brief Count the cracks of `state` over `series` (segments, discs or centres as `boxes` says;
/// saturation never drops a size here, it makes it unusable) and find the scaling range.
ScalingResult analyse_scaling(const dem::CrackRecord& record, const Specimen& specimen, const std::vector<double>& series,
                              const BoxOptions& boxes, const StrainState& state, const std::optional<LoadCurve>& curve,
                              const ScalingOptions& options);

/// The per-state JSON of the summary table's `scaling` entry: D over the range, the range, the
/// null model's D by the same rule, the counts and local slopes of the wide series.
app::Json scaling_json(const ScalingResult& real, const ScalingResult& null);

/// @brief `scaling.csv` (one row per state and size: state,set,strain,box_size_m,N,
/// occupied_fraction,usable,local_slope_to_next,in_range,N_null) into `out`.
void write_scaling_csv(const std::string& out, const std::vector<StateResult>& states,
                       const std::vector<ScalingResult>& real, const std::vector<ScalingResult>& null);

/// @brief Figures of the wide count per set of states (split at the peak when known): the local
/// slopes against the box size with each state's scaling range drawn heavy
/// (`scaling_slopes_<set>[_pre_peak|_post_peak].png`), and the counts over the wide series with D
/// over the range (`scaling_counts_<set>…png`). Returns the file names written.
std::vector<std::string> write_scaling_figures(const std::string& out, const std::vector<StateResult>& states,
                                               const std::vector<ScalingResult>& real, const std::optional<LoadCurve>& curve);

}  // namespace sedrock::cracks
