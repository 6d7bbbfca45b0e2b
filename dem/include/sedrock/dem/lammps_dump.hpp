// The LAMMPS text dump of a granular run (`dump custom ... id x y z radius`), read into a sedrock
// pack: the first piece of LAMMPS as sedrock's engine for packs beyond one machine (issue 22).
// The last snapshot of the file is taken. SI units are assumed (the exporter writes `units si`).
#pragma once
#include <array>
#include <string>

#include "sedrock/dem/pack.hpp"

namespace sedrock::dem {

/// One snapshot of a LAMMPS dump.
struct LammpsDump {
  long long timestep = 0;
  /// ITEM: BOX BOUNDS, xlo xhi ylo yhi zlo zhi (m), and each axis's boundary flags ("pp", "ff",
  /// "fs", ...): an axis is periodic when its flags are "pp".
  std::array<double, 6> bounds{};
  std::array<std::string, 3> boundary{};
  std::array<bool, 3> periodic{};
  /// The grains (id, x, y, z, r); `box` is the dump's box bounds and `periodic` its periodic axes.
  /// Positions come from x y z, from the unwrapped xu yu zu, or from the scaled xs ys zs; the
  /// radius from `radius` or half of `diameter`.
  Pack pack;
};

/// @brief Read the last snapshot of a LAMMPS text dump (one or more snapshots of
/// `ITEM: TIMESTEP`, `ITEM: NUMBER OF ATOMS`, `ITEM: BOX BOUNDS`, `ITEM: ATOMS <columns>`).
/// Throws InputError naming the file and line for: no snapshot; a missing or unknown section; an
/// atoms header without an `id`, a position (x/xu/xs on every axis) or a radius (`radius` or
/// `diameter`) column; a triclinic box; a row with too few or too many fields, a number that is
/// not finite, a radius that is not positive; a duplicate id; fewer rows than NUMBER OF ATOMS (a
/// truncated file). The pack is 3D.
LammpsDump read_lammps_dump(const std::string& path);
/// The same from the dump's text; `source` names it in errors.
LammpsDump parse_lammps_dump(const std::string& text, const std::string& source);

}  // namespace sedrock::dem
