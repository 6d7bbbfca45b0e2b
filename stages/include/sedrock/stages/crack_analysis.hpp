// The steps of sedrock-cracks between reading the files and writing the outputs: the specimen,
// the series of box sizes, the loading curve, and for each state (the cracks up to an axial strain)
// the counts N(a), the fractal dimension D and the damage DP (Sec. IV, Eq. 17-20).
#pragma once
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "sedrock/analysis/fractal.hpp"
#include "sedrock/analysis/regression.hpp"
#include "sedrock/analysis/stress_strain.hpp"
#include "sedrock/dem/crack_io.hpp"
#include "sedrock/voxel/crack_box_count.hpp"

namespace sedrock::cracks {

/// What is counted: the boxes a crack's segment (2D) or disc (3D) meets, or the boxes holding a
/// crack centre.
enum class CountMode { Segments, Centres };

/// The paper's ten states (Figs. 18-19): axial strain (fraction) and D; the peak is the sixth.
inline const std::vector<double> kPaperStrains(std::begin(analysis::kPaperStrains), std::end(analysis::kPaperStrains));
inline const std::vector<double> kPaperD{0.44, 0.66, 0.78, 0.97, 1.07, 1.17, 1.23, 1.28, 1.33, 1.38};
inline constexpr double kPaperPeakStrain = 0.00614;
/// Eq. 17 (x = 100 ε), Eq. 18 (pre-peak, x = σ̄), Eq. 19 (post-peak): {a, b, c} of a x² + b x + c.
inline constexpr double kPaperEq[3][3] = {{-1.40, 4.90, -1.35}, {18.88, -30.23, 12.43}, {63.99, -130.53, 67.71}};

/// The specimen the boxes cover, and the record's dimension.
struct Specimen {
  voxel::AlignedBox box;
  int dimension = 2;
  bool from_record = false;  ///< `# box` given (else the cracks' bounding box)
  double width() const;      ///< the smallest extent (m)
};

/// @brief The specimen: the record's `# box`, else the bounding box of the cracks' geometry. Every
/// crack centre must lie in it: else InputError naming `source`, the crack's id and its line
/// (`row_lines[k]` is the file line of crack k; empty: no line numbers).
Specimen specimen_of(const dem::CrackRecord& record, const std::vector<long>& row_lines, const std::string& source);

/// Line numbers of the data rows of a CSV file (after the header; '#' and blank lines skipped).
std::vector<long> data_row_lines(const std::string& path);

/// Box-size choices (m). Unset sizes take the defaults: a_max = width/8, a_min = mean crack length.
struct BoxOptions {
  std::optional<double> box_min_m, box_max_m;
  double factor = 2;
  int offsets = 4;
  voxel::OffsetStatistic statistic = voxel::OffsetStatistic::Minimum;
  CountMode count = CountMode::Segments;
  bool keep_saturated = false;  ///< keep sizes at which more than half of the boxes are occupied
};

/// @brief The geometric series of box sizes, largest first. Throws InputError naming '--box-min',
/// '--box-max' or '--box-factor' when the range is empty, reversed or holds fewer than three sizes.
std::vector<double> box_series(const Specimen& specimen, const dem::CrackRecord& record, const BoxOptions& options);

/// The loading curve from stress_strain.csv.
struct LoadCurve {
  std::vector<double> step, strain, sigma1_pa, broken_bonds;  ///< broken_bonds empty if the column is absent
  double peak_strain = 0, peak_stress_pa = 0, end_strain = 0;
  /// σ1 at `strain`, interpolated linearly between the rows around its first crossing; nullopt
  /// past the curve's last row (the stress there was never measured).
  std::optional<double> stress_at(double strain) const;
};
/// @brief Read the columns needed; throws InputError naming `source` if the curve has fewer than two
/// rows, its axial strain decreases anywhere or never increases, or σ1 is nowhere positive.
LoadCurve load_curve_of(const dem::StressStrainTable& table, const std::string& source);

/// A state to analyse: every crack with axial_strain <= strain.
struct StrainState {
  double strain = 0;
  /// "paper" (the paper's strains), "peak" (the same fractions of this record's peak), "broken"
  /// (the strains of equal broken fractions), "user", "all"
  std::string set;
  int paper_index = -1;  ///< 0..9: the paper's state it stands for
  double broken_target = -1;  ///< set "broken": the broken fraction the state was chosen for
};

/// The analysis of one state.
struct StateResult {
  StrainState state;
  long broken_bonds = 0;                 ///< cracks in the state
  std::optional<double> dp;              ///< Eq. 20, when the bond count is known
  std::optional<double> stress_pa, sigma_bar;
  bool post_peak = false;                ///< strain beyond the peak strain (peak known)
  std::vector<voxel::BoxCountAt> counts; ///< N(a) at every size of the series
  std::vector<bool> fitted;              ///< sizes used for D (not saturated)
  std::optional<analysis::BoxCountingFit> fit;
  std::string note;                      ///< why there is no D
};

/// @brief The null model of a record's geometry (issue 19): the same cracks (strain, length, mode,
/// id) at centres drawn uniformly in the specimen's box and with normals drawn uniformly (2D: an
/// angle in [0, π) in the plane; 3D: a direction on the sphere), from a 64-bit Mersenne twister
/// seeded with `seed`. Counted with the same boxes as the record, its D says how much of the
/// record's D the crack count and sizes alone give.
dem::CrackRecord null_record(const dem::CrackRecord& record, const Specimen& specimen, std::uint64_t seed);

/// @brief Count, fit and measure one state. `bonds` <= 0: no DP.
StateResult analyse_state(const dem::CrackRecord& record, const Specimen& specimen, const std::vector<double>& series,
                          const BoxOptions& options, const StrainState& state, long bonds,
                          const std::optional<LoadCurve>& curve);

/// A least-squares quadratic of D (Eq. 17, 18 or 19) beside the paper's.
struct EquationFit {
  std::string name;     ///< "eq17", "eq18", "eq19"
  std::string x_name;   ///< "100*strain" or "sigma_bar"
  std::optional<analysis::QuadraticFit> fit;
  std::vector<double> x, d;  ///< the data fitted
  double x_min = 0, x_max = 0;
  double paper[3] = {0, 0, 0};
  double max_difference = 0;  ///< max |ours − paper's| over [x_min, x_max]
  std::string note;           ///< why there is no fit
};

/// @brief Eq. 17 over every state with a D; Eq. 18 / 19 over the states at or before / at or
/// after the peak strain (needs the loading curve). Fewer than three distinct x: no fit, a note.
std::vector<EquationFit> fit_equations(const std::vector<StateResult>& states, const std::optional<LoadCurve>& curve);

/// Spearman's ρ of D against strain over the states with at least `min_cracks` cracks and a D
/// (distinct strains); nullopt if fewer than three such states.
std::optional<double> spearman_d_strain(const std::vector<StateResult>& states, long min_cracks, int* used = nullptr);

/// The strain at which D first crosses 1 between consecutive states (linear interpolation).
std::optional<double> d_crosses_one(const std::vector<StateResult>& states);

/// Check of the crack record against the broken_bonds column: cracks with step <= the row's step.
struct BondCheck {
  long rows = 0, mismatches = 0;
  long first_step = -1, first_column = 0, first_record = 0;  ///< the first mismatching row
};
BondCheck check_broken_bonds(const dem::CrackRecord& record, const LoadCurve& curve);

}  // namespace sedrock::cracks
