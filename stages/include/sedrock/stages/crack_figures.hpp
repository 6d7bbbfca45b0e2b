// The PNG figures of sedrock-cracks, in the style of the paper's Figs. 17-22: crack maps, log N
// against log 1/a for each state, D against strain and against normalised stress, DP against
// strain, and the loading curve.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sedrock/stages/crack_analysis.hpp"
#include "sedrock/stages/plot.hpp"

namespace sedrock::cracks {

struct FigureInputs {
  const dem::CrackRecord& record;
  const Specimen& specimen;
  const std::vector<StateResult>& states;
  const std::vector<EquationFit>& fits;
  const std::optional<LoadCurve>& curve;
  long bonds = -1;  ///< bonds at the start of loading (<= 0: unknown)
};

/// @brief The line N = exp(intercept) (1/a)^D of a box-counting fit (a in mm) on a log-log plot of N
/// against 1/a (1/mm), from `inv_a_lo` to `inv_a_hi`; no legend entry.
void add_box_count_fit(app::Plot& plot, const analysis::BoxCountingFit& fit, double inv_a_lo, double inv_a_hi,
                       app::Colour colour);

/// @brief Write the figures into `out` (atomically); returns the file names written.
std::vector<std::string> write_figures(const std::string& out, const FigureInputs& in);

}  // namespace sedrock::cracks
