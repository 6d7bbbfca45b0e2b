// The crack record of a compression test (cracks.csv: one broken bond a row) and the test's
// stress–strain table (stress_strain.csv): one reader and one writer shared by the app that runs
// the test (sedrock-biaxial) and the app that analyses the cracks (sedrock-cracks).
// Format: docs/file-formats.md.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

/// How a bond broke: its normal (tensile) strength or its shear strength was exceeded.
enum class CrackMode { Tension, Shear };

/// @brief One micro-crack (a broken bond). A 2D crack is the segment of length `length_m` through
/// `x_m` perpendicular to `normal`; a 3D crack the disc of that diameter normal to `normal`.
struct Crack {
  std::int64_t id = 0;
  long step = 0;            ///< solver step at which the bond broke
  double axial_strain = 0;  ///< axial strain of the specimen then (fraction)
  Vec3 x_m = Vec3::Zero();     ///< contact point (m); z = 0 in 2D
  Vec3 normal = Vec3::UnitX(); ///< unit line of centres; the crack lies in the plane normal to it
  double length_m = 0;         ///< 2 min(Ra, Rb): segment length in 2D, disc diameter in 3D
  CrackMode mode = CrackMode::Tension;
  std::int64_t grain_a = 0, grain_b = 0;
};

/// The whole record of a test.
struct CrackRecord {
  int dimension = 2;  ///< 2 if every z and nz is 0, else 3 (the reader decides; the writer takes it)
  bool has_box = false;
  Box box;            ///< the specimen at the start of loading: "# box x0 x1 y0 y1 z0 z1"
  long n_bonds = -1;  ///< bonds at the start of loading ("# n_bonds N"); -1 if absent
  std::vector<Crack> cracks;
};

/// "tension" / "shear".
const char* crack_mode_name(CrackMode mode);

/// @brief Write `record` as cracks.csv, atomically (write_file_atomic), 17 significant digits.
/// In 2D the z and nz columns are written as 0 and must be 0 in the record. Throws InputError on a
/// 2D record with a nonzero z or nz, a non-finite value or a non-positive length.
void write_cracks_csv(const std::string& path, const CrackRecord& record);

/// @brief Read cracks.csv: columns found by name (case-insensitive, any order, extra columns
/// ignored): id, step, axial_strain, x_m, y_m, nx, ny, length_m, mode, grain_a, grain_b, and
/// z_m, nz (optional together: absent means 2D). `#` comment lines anywhere; `# box` and
/// `# n_bonds` optional; CRLF accepted; numbers parsed whole; the normal must be a unit vector
/// (within 1e-6; it is renormalised), lengths positive, ids unique, mode tension or shear. A header
/// with no rows is a valid, empty record. Throws InputError naming the file, the line and the column.
CrackRecord read_cracks_csv(const std::string& path);

/// Parse cracks.csv text (the same rules); `source` names it in error messages.
CrackRecord parse_cracks_csv(const std::string& text, const std::string& source);

/// @brief stress_strain.csv: a header naming the columns, one row a line, every cell a finite number.
/// Columns are found by name; `step`, `axial_strain` and `sigma1_pa` are required, the others
/// are kept by name (sedrock-biaxial writes step, time_s, axial_strain, lateral_strain,
/// volumetric_strain, sigma1_pa, sigma3_pa, q_pa, broken_bonds, broken_tension, broken_shear).
struct StressStrainTable {
  std::vector<std::string> columns;         ///< names as written in the header
  std::vector<std::vector<double>> rows;    ///< rows[i][column]
  /// Index of the column `name` (case-insensitive), -1 if absent.
  int column(const std::string& name) const;
};

/// @brief Read stress_strain.csv (`#` comments, CRLF accepted, at least one row). Throws InputError
/// naming the file, the line and the column.
StressStrainTable read_stress_strain_csv(const std::string& path);

/// Parse stress_strain.csv text (the same rules); `source` names it in error messages.
StressStrainTable parse_stress_strain_csv(const std::string& text, const std::string& source);

}  // namespace sedrock::dem
