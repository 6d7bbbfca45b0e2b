// A small nonlinear solver for calibrations (GSL's hybrid method underneath, kept out of this header).
#pragma once
#include <functional>
#include <vector>

namespace sedrock::analysis {

struct RootResult {
  std::vector<double> x;        ///< the root found (or the last iterate)
  std::vector<double> residual; ///< f(x)
  int iterations = 0;
  int evaluations = 0;
  bool converged = false;
};

/// @brief Solve f(x) = 0 for x in R^n (n >= 1) from `x0` with GSL's hybridsj (Powell's hybrid
/// method) and a forward-difference Jacobian of step `jacobian_step` (large enough to rise above the
/// noise of f: a simulation's result is not smooth at 1e-8); stops when every |f_i| < `tolerance` or
/// after `max_iterations`. Every evaluation of `f` is counted. Throws std::invalid_argument.
RootResult solve_roots(const std::function<std::vector<double>(const std::vector<double>&)>& f,
                       const std::vector<double>& x0, double tolerance, int max_iterations,
                       double jacobian_step = 0.05);

}  // namespace sedrock::analysis
