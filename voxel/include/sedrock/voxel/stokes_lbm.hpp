// Steady Stokes permeability of a label image: a two-relaxation-time (TRT) lattice Boltzmann
// scheme on D3Q19 with the linear (Stokes) equilibrium, half-way bounce-back on the voxel faces of
// the solid, and a uniform body force. With the "magic" product Λ = (τ+ − ½)(τ− − ½) held fixed,
// the steady solution does not depend on τ+ (Ginzburg, d'Humières & Kuzmin 2008), and Λ = 3/16
// puts the no-slip wall exactly on the voxel face for a plane Poiseuille flow. Only pore voxels
// are stored (pore_graph.hpp). Lengths are in voxels inside; the caller multiplies k by h².
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"
#include "sedrock/voxel/pore_graph.hpp"

namespace sedrock::voxel {

/// The rule that chooses τ+ when StokesOptions::tau is not set (auto_tau_plus):
/// ν = (τ+ − ½)/3 = kAutoTauFactor r_h²/L, τ+ kept in [kAutoTauMin, kAutoTauMax].
constexpr double kAutoTauFactor = 2.4, kAutoTauMin = 0.55, kAutoTauMax = 3.0;

/// @brief The knobs of the Stokes solve.
struct StokesOptions {
  /// τ+ (symmetric relaxation time), > 0.5, ν = (τ+ − ½)/3 voxel²/step. Not set (the default):
  /// auto_tau_plus() of the sample's hydraulic radius and the domain's length along the axis.
  std::optional<double> tau;
  double magic = 3.0 / 16.0;    ///< Λ = (τ+ − ½)(τ− − ½), > 0
  double tolerance = 1e-5;      ///< converged when k changes by less than this (relative) over one check
  long check_every = 100;       ///< steps between convergence checks, >= 1
  long max_steps = 2'000'000;   ///< give up (converged = false) after this many steps
  int threads = 0;              ///< OpenMP threads; 0: every core
  bool keep_velocity = false;   ///< return the velocity field of the sample
  /// Close the diagonal links that cross a solid edge (two pore voxels sharing only an edge, both
  /// voxels beside it solid): the voxel image has no opening there. Off, D3Q19 leaks through every
  /// such edge, a leak that shrinks only as 1/N when the voxels are split in N³.
  bool seal_edges = true;
  /// Called after every check: step, current k (voxel²), residual. Return false to stop (the result
  /// is then not converged).
  std::function<bool(long step, double k_voxel2, double residual)> progress;
};

/// @brief The outcome of one Stokes solve along one axis.
struct StokesResult {
  bool percolates = false;      ///< false: no connected pore path along the axis, k = 0, nothing solved
  bool converged = false;
  long steps = 0;
  double residual = 0;          ///< last relative change of k over one check interval
  double permeability_voxel2 = 0;  ///< k / h² (superficial velocity · ν / driving gradient)
  double tau = 0, magic = 0, tau_minus = 0;  ///< the τ+ solved with (chosen, or as given), Λ, τ−
  bool tau_chosen = false;      ///< τ+ was chosen by auto_tau_plus (StokesOptions::tau not set)
  /// The sample's pore voxels over its pore–solid voxel faces (faces on the sealed domain walls
  /// included): the hydraulic radius r_h in voxels (infinite without solid).
  double hydraulic_radius_voxels = 0;
  std::int64_t length_voxels = 0;  ///< the domain's length along the axis (sample and reservoirs)
  std::int64_t nodes = 0;       ///< fluid nodes solved (sample and reservoirs)
  std::int64_t sample_nodes = 0;
  /// Superficial velocity along the axis over the sample and the largest node speed, per unit
  /// driving gradient (voxels per step per unit lattice force density): scale by k·G/μ / q.
  double superficial_velocity = 0, max_speed = 0;
  /// With keep_velocity: 3 floats per sample voxel (x fastest), the velocity divided by the
  /// superficial velocity along the axis (0 in solid and dropped voxels).
  std::vector<float> velocity;
  std::string message;          ///< why nothing was solved, or why it stopped
};

/// @brief The τ+ chosen when StokesOptions::tau is not set: ν = (τ+ − ½)/3 = 2.4 r_h²/L, τ+ kept
/// in [0.55, 3] (the constants above). Two slow modes set the number of steps: momentum crossing a pore, at a rate ∝ ν/r_h²,
/// and pressure crossing the domain's length L, at a rate ∝ k c_s²/(ν φ L²) with k ∝ φ r_h²
/// (Kozeny); the fastest approach balances them, ν ∝ r_h²/L. The constant 2.4 is measured: fitted
/// to the τ+ that brought k within 1% in the fewest steps on four columns of the cemented rock, and
/// checked on a compacted and a sedimented pack (docs/transport.md, "Convergence"). k itself does
/// not depend on τ+ (Λ fixed).
double auto_tau_plus(double hydraulic_radius_voxels, double length_voxels);

/// @brief Bytes a Stokes solve of `nodes` fluid nodes in a domain of `domain_voxels` voxels holds
/// (populations ×2, links, coordinates, the voxel map), without the velocity field.
std::int64_t stokes_memory_bytes(std::int64_t nodes, std::int64_t domain_voxels);

/// @brief Solve the Stokes flow of `volume` along `axis` and return its permeability. Throws
/// InputError for bad options (a τ+ ≤ ½, Λ ≤ 0, a check interval below 1, a NaN) or a graph too large
/// for 32-bit links. A run that diverges or reaches max_steps returns converged = false with a
/// message; a volume with no path along the axis returns percolates = false and k = 0 at once.
StokesResult solve_stokes(const LabelVolume& volume, int axis, const TransportBoundaries& b, const StokesOptions& o);

}  // namespace sedrock::voxel
