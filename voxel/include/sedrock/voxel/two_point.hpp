// Two-point correlation S2(r) of a phase: the probability that two points a lag r apart both lie in
// it. Computed by FFT (FFTW) on a zero-padded image so the image is not treated as periodic.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "sedrock/voxel/label_grid.hpp"

namespace sedrock::voxel {

struct TwoPointCorrelation {
  std::vector<double> r_voxels;  ///< radial bin centres (voxels): bin b holds lags with round(|Δ|) = b
  std::vector<double> s2;        ///< radial S2: Σ over the bin of pair counts / Σ of pair positions
  std::array<std::vector<double>, 3> along_axis;  ///< S2(Δ e_a) for Δ = 0..max_lag
  double voxel_m = 0;
};

/// @brief S2 of the voxels with label `phase` for lags |Δ_a| ≤ max_lag (voxels; default: half the
/// smallest extent > 1). The image is zero-padded to n_a + max_lag in each axis (rounded up to
/// even), so the circular FFT autocorrelation C(Δ) = Σx I(x)·I(x+Δ) never wraps for |Δ_a| ≤ max_lag
/// and counts only pairs inside the image; S2(Δ) = C(Δ)/Π(n_a − |Δ_a|) (the number of such pairs).
/// S2(0) is the phase fraction. Memory: about 16·Π(n_a + max_lag) bytes.
TwoPointCorrelation two_point_correlation(const LabelVolume& volume, Label phase = Label::pore,
                                          std::int64_t max_lag = -1);

/// @brief S2 at one lag by direct counting over all pairs inside the image (the check of the FFT).
double two_point_direct(const LabelVolume& volume, Label phase, const std::array<std::int64_t, 3>& lag);

}  // namespace sedrock::voxel
