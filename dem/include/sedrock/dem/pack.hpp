// A grain pack in SI units: the data exchanged between stages (pack.csv, see docs/file-formats.md).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sedrock::dem {

/// Axis-aligned box [lo, hi] in metres.
struct Box {
  std::array<double, 3> lo{0, 0, 0};
  std::array<double, 3> hi{0, 0, 0};
  double extent(int axis) const { return hi[axis] - lo[axis]; }
};

/// One grain: centre (m) and radius (m). In 2D, z = 0.
struct Grain {
  std::int64_t id = 0;
  double x = 0, y = 0, z = 0;
  double r = 0;
};

/// A pack: grains plus the box that confined them.
struct Pack {
  std::vector<Grain> grains;
  Box box;            ///< the confining box (from `# box`, else the grains' bounds)
  bool has_box = false;  ///< true if the file gave `# box`
  int dimension = 3;  ///< 2 for disks (z column absent or all zero), 3 for spheres
  std::int64_t seed = -1;  ///< the seed that made the pack (`# seed N`), -1 if unknown
  /// Periodic axes of the box (`# periodic x y`): the pack repeats across them, grains may
  /// straddle the boundary.
  std::array<bool, 3> periodic{false, false, false};
};

/// Bounds of the grains (centre ± r) as a box.
Box grain_bounds(const Pack& pack);

/// @brief Read a pack CSV (columns found by name: x,y[,z],r or radius[,id]; '#' comments anywhere;
/// `# box x0 x1 y0 y1 z0 z1`; CRLF accepted). Throws InputError naming the file, line and column.
Pack read_pack_csv(const std::string& path);

/// Parse pack CSV text (the same rules); `source` names it in error messages.
Pack parse_pack_csv(const std::string& text, const std::string& source);

/// @brief Write a pack CSV atomically (to `path.tmp`, then renamed). Units: metres.
void write_pack_csv(const std::string& path, const Pack& pack, const std::string& comment = "");

/// Check radii finite and positive, centres finite, radius smaller than the box. Throws InputError.
void validate_pack(const Pack& pack, const std::string& source);

/// @brief Every check a pack read from a file gets, on a pack built in memory (the Python module's
/// write_pack): dimension 2 or 3, a finite box with x1 > x0 if it has one, periodic axes only with
/// a box (and no periodic z in 2D), z = 0 in 2D, validate_pack, unique ids and every centre inside
/// the box. Errors name `source` and the grain's index. Throws InputError.
void check_pack(const Pack& pack, const std::string& source);

}  // namespace sedrock::dem
