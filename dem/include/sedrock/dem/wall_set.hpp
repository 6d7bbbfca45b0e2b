// The walls of a run and what the pair loop keeps per wall between steps: one of System's parts
// (system.hpp). Solver units throughout.
#pragma once
#include <cstddef>
#include <vector>

#include "sedrock/dem/particles.hpp"
#include "sedrock/dem/wall.hpp"

namespace sedrock::dem {

/// The planes, each grain's tangential history against each of them, the grains near each at the
/// last neighbour-list build (the only ones the wall pass looks at) with the wall's point then,
/// and which walls had their friction set explicitly.
struct WallSet {
  std::vector<Wall> planes;
  std::vector<std::vector<Vec3>> shear;      ///< [wall][grain] tangential history
  std::vector<bool> friction_set;            ///< [wall] friction given explicitly (kept when the grains' changes)
  std::vector<std::vector<int>> candidates;  ///< [wall] grains within r + skin at the last build, ascending
  std::vector<Vec3> reference_point;         ///< [wall] its point at the last build

  std::size_t size() const { return planes.size(); }
  /// Appends `w` with a zero history for `n_grains` grains; the candidates are redrawn at the next
  /// step. Returns its index.
  int add(const Wall& w, std::size_t n_grains);
  /// A grain was appended: a zero history against every wall.
  void add_grain();
  /// Wall `i`'s friction was set explicitly (set_wall_friction): kept when the grains' changes.
  void mark_friction_given(std::size_t i);
  /// Some wall has moved more than skin/2 since the last build (or the walls changed).
  bool moved_too_far(double skin) const;
  /// @brief Grains within r + skin of each wall (r + 2 skin without `reset_reference`: after a
  /// restart grains and walls may already have moved skin/2 since the reference); the history of
  /// every other grain is forgotten. While no grain and no wall moves more than skin/2, every
  /// grain-wall contact is among them.
  void build_candidates(const Particles& p, double skin, bool reset_reference);
  /// The histories follow a spatial sort of the grains (new grain k was grain perm[k]).
  void permute_grains(const std::vector<int>& perm);
  /// Specimen-following walls (area_walls set): the loaded area from the present distance between
  /// their opposite walls.
  void update_areas();
  /// @brief The step's wall motion, before the drift: each servo wall's speed from its stress
  /// error (a PFC servo's gain α A/(K Δt) with K the contact law `law_index`'s servo stiffness of
  /// its contacts), then every moving wall advanced by v dt.
  void advance(double dt, std::size_t law_index);
};

}  // namespace sedrock::dem
