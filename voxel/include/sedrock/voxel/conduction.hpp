// The formation factor of a label image: electrical conduction through the pore fluid (label 0)
// with insulating solid (grain, cement and clay), F = σ_fluid / σ_rock along one axis. A
// finite-volume Laplace equation on the pore voxels (unit conductance across every face shared by
// two pore voxels, none across a pore–solid face), solved by conjugate gradients with a Jacobi
// preconditioner. Between electrodes the potential is fixed on the sample's two faces (half a
// voxel from the first and last pore voxels); a periodic cell carries a potential drop across
// its seam.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "sedrock/voxel/label_grid.hpp"
#include "sedrock/voxel/pore_graph.hpp"

namespace sedrock::voxel {

struct ConductionOptions {
  double tolerance = 1e-9;        ///< converged when ‖b − Aφ‖ / ‖b‖ falls below this
  long max_iterations = 200'000;
  int threads = 0;                ///< OpenMP threads; 0: every core
  /// Called every 100 iterations: iteration, relative residual. Return false to stop.
  std::function<bool(long iteration, double residual)> progress;
};

struct ConductionResult {
  bool percolates = false;        ///< false: no connected pore path, F infinite (reported as null)
  bool converged = false;
  long iterations = 0;
  double residual = 0;            ///< the last relative residual
  double formation_factor = 0;    ///< σ_fluid / σ_rock (infinite without a path)
  double conductivity_ratio = 0;  ///< 1 / F
  std::int64_t nodes = 0;
  std::string message;
};

/// @brief Bytes a conduction solve of `nodes` pore nodes in a domain of `domain_voxels` holds.
std::int64_t conduction_memory_bytes(std::int64_t nodes, std::int64_t domain_voxels);

/// @brief The formation factor of `volume` along `axis`. Throws InputError for bad options.
ConductionResult solve_conduction(const LabelVolume& volume, int axis, const TransportBoundaries& b,
                                  const ConductionOptions& o);

}  // namespace sedrock::voxel
