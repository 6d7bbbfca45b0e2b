// Metrics of a compression test's stress-strain record (paper Sec. IV, Fig. 15): Young's modulus
// and Poisson's ratio over the pre-peak range 0.25 <= q/q_peak <= 0.5, the peak, the strain at a
// broken-bond fraction, and the principal axis of a crack cloud (the shear band's inclination).
#pragma once
#include <vector>

namespace sedrock::analysis {

struct CompressionMetrics {
  bool peak_found = false;       ///< a peak index was given (else the largest q reached is used)
  int peak_index = -1;           ///< sample of the peak (or of the largest q)
  double peak_deviator_pa = 0;   ///< q at the peak
  double peak_sigma1_pa = 0;     ///< σ1 at the peak
  double strain_at_peak = 0;
  double youngs_modulus_pa = 0;  ///< least-squares slope of q against ε1 over the fit range
  double youngs_r2 = 0;
  double poisson_ratio = 0;      ///< −Δε_lateral/Δε1: minus the slope of ε_lat (compression +) against ε1
  int fit_points = 0;
};

/// @brief Metrics from samples (ε1, ε_lateral compression-positive, q, σ1; same length). `peak_index`
/// is the sample of the detected peak or -1. Throws std::invalid_argument on mismatched lengths,
/// no samples, or fewer than 2 samples in the fit range.
CompressionMetrics compression_metrics(const std::vector<double>& axial_strain, const std::vector<double>& lateral_strain,
                                       const std::vector<double>& q_pa, const std::vector<double>& sigma1_pa,
                                       int peak_index);

/// First axial strain at which broken/total reaches `fraction` (-1 if never).
double strain_at_broken_fraction(const std::vector<double>& axial_strain, const std::vector<double>& broken,
                                 double total, double fraction);

/// Broken fraction at axial strain `strain`: the last sample with ε1 <= strain (-1 beyond the record).
double broken_fraction_at(const std::vector<double>& axial_strain, const std::vector<double>& broken, double total,
                          double strain);

/// @brief `value` (σ1, say) at axial strain `strain`: linear between the two samples around the
/// first crossing of `strain` (the strain never decreases); the first sample's value before the
/// record, NaN past its end (unknown, not flat). Throws std::invalid_argument on mismatched lengths.
double value_at_strain(const std::vector<double>& axial_strain, const std::vector<double>& value, double strain);

/// The paper's ten strains of Figs. 18-21 (fractions): 0.407 ... 0.714%, the peak at 0.614%.
inline constexpr double kPaperStrains[10] = {0.00407, 0.00495, 0.00523, 0.00557, 0.00585,
                                             0.00614, 0.00633, 0.00660, 0.00689, 0.00714};

/// σ̄ at those strains that the paper's own fits imply (issue 19): its Eq. 18 (pre-peak, the larger
/// root) and Eq. 19 (post-peak, the smaller root) solved at its Figs. 18-19 D values, 1 at the peak.
/// The paper prints no stress; these follow from its fits (test: SigmaBar.ThePapersPointsSolveItsFits).
inline constexpr double kPaperSigmaBar[10] = {0.877, 0.933, 0.955, 0.985, 0.999, 1.0, 0.983, 0.974, 0.966, 0.959};

/// @brief The normalized stress σ̄ = σ1/max σ1 at the paper's ten strains (Fig. 15, Eqs. 18-19),
/// NaN past the record's end. Throws std::invalid_argument on mismatched lengths or no positive σ1.
std::vector<double> sigma_bar_at_paper_strains(const std::vector<double>& axial_strain,
                                               const std::vector<double>& sigma1_pa);

/// @brief Angle (degrees, 0..90) between the principal (major) axis of a 2D point cloud and the y
/// axis (the load axis). Needs at least 3 points. Blind to a conjugate (X-shaped) pair of bands,
/// whose cloud is symmetric about the load axis: use find_shear_band (shear_band.hpp) for those.
double principal_axis_angle_deg(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sedrock::analysis
