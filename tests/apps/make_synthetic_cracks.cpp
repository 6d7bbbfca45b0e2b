// A synthetic compression test for sedrock-cracks until sedrock-biaxial writes real records:
// writes cracks.csv and stress_strain.csv in the formats of dem/crack_io.hpp. Cracks break at an
// accelerating rate (cumulative count ∝ ε⁶, 7.5% of the bonds by ε = 0.714% as in the paper),
// first scattered at random over the specimen, then more and more of them in an inclined band
// (60° from the horizontal) through the centre; their length is 2 min(Ra, Rb) with R ~ U[0.20,
// 0.26] mm. The loading curve peaks at ε = 0.614%. Not physics: a plausible record to exercise
// the analysis end to end.
//
//   make_synthetic_cracks OUT_DIR [SEED] [SCALE]     (SCALE shrinks the 40 x 60 mm specimen)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/crack_io.hpp"
#include "sedrock/dem/random.hpp"

using namespace sedrock;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: make_synthetic_cracks OUT_DIR [SEED] [SCALE]\n";
    return 2;
  }
  const std::string out = argv[1];
  const std::uint64_t seed = argc > 2 ? std::stoull(argv[2]) : 1;
  const double scale = argc > 3 ? std::stod(argv[3]) : 1.0;
  std::filesystem::create_directories(out);
  dem::Random rng(seed);

  const double w = 0.040 * scale, h = 0.060 * scale, margin = 0.3e-3;
  const long n_bonds = std::lround(24084 * scale * scale), n_grains = std::lround(12130 * scale * scale);
  const double eps_end = 0.00714, eps_peak = 0.00614, eps_per_step = 1e-7, rate_per_s = 2.5e-2;
  const long steps = std::lround(eps_end / eps_per_step);
  const long n_cracks = std::lround(0.075 * static_cast<double>(n_bonds));
  const double band_angle = 60.0 * M_PI / 180, band_sigma = 1.2e-3 * std::sqrt(scale);
  const double bx = std::cos(band_angle), by = std::sin(band_angle);  // along the band
  const double cx = 0.5 * w, cy = 0.5 * h;

  dem::CrackRecord rec;
  rec.dimension = 2;
  rec.has_box = true;
  rec.box.lo = {0, 0, 0};
  rec.box.hi = {w, h, 0};
  rec.n_bonds = n_bonds;
  for (long k = 0; k < n_cracks; ++k) {
    dem::Crack c;
    c.id = k;
    const double eps = eps_end * std::pow((static_cast<double>(k) + 0.5) / static_cast<double>(n_cracks), 1.0 / 6);
    c.step = std::max<long>(1, std::lround(std::ceil(eps / eps_per_step)));
    c.axial_strain = static_cast<double>(c.step) * eps_per_step;
    // Share of cracks in the band: none before 0.45%, 85% from the peak on.
    const double p_band = std::clamp((c.axial_strain - 0.0045) / (eps_peak - 0.0045), 0.0, 1.0) * 0.85;
    const bool in_band = rng.uniform() < p_band;
    double x, y;
    for (;;) {
      if (in_band) {
        const double along = rng.uniform(-0.6, 0.6) * std::hypot(w, h), across = band_sigma * rng.normal();
        x = cx + along * bx - across * by;
        y = cy + along * by + across * bx;
      } else {
        x = rng.uniform(0, w);
        y = rng.uniform(0, h);
      }
      if (x > margin && x < w - margin && y > margin && y < h - margin) break;
    }
    c.x_m = dem::Vec3(x, y, 0);
    // In the band the cracks line up with it (normal across the band, ±30°); elsewhere at random.
    const double a = in_band ? band_angle + M_PI / 2 + rng.uniform(-M_PI / 6, M_PI / 6) : rng.uniform(0, M_PI);
    c.normal = dem::Vec3(std::cos(a), std::sin(a), 0);
    c.length_m = 2 * std::min(rng.uniform(0.20e-3, 0.26e-3), rng.uniform(0.20e-3, 0.26e-3));
    c.mode = rng.uniform() < (in_band ? 0.4 : 0.7) ? dem::CrackMode::Tension : dem::CrackMode::Shear;
    c.grain_a = static_cast<std::int64_t>(rng.uniform() * static_cast<double>(n_grains));
    c.grain_b = (c.grain_a + 1 + static_cast<std::int64_t>(rng.uniform() * static_cast<double>(n_grains - 1))) % n_grains;
    rec.cracks.push_back(c);
  }
  dem::write_cracks_csv(out + "/cracks.csv", rec);

  // The loading curve: σ1 = P3 + q_peak f(ε/ε_peak), f = r(2 - r) up to the peak, 1 - 4(r - 1)² after.
  const double p3 = 28e6, q_peak = 150e6;
  std::ostringstream s;
  s << "# synthetic stress-strain curve (make_synthetic_cracks, seed " << seed << ")\n";
  s << "step,time_s,axial_strain,lateral_strain,volumetric_strain,sigma1_pa,sigma3_pa,q_pa,broken_bonds,broken_tension,"
       "broken_shear\n";
  s.precision(12);
  std::size_t next = 0;
  long tension = 0, shear = 0;
  for (long step = 0; step <= steps; step += 200) {
    while (next < rec.cracks.size() && rec.cracks[next].step <= step) {
      (rec.cracks[next].mode == dem::CrackMode::Tension ? tension : shear)++;
      ++next;
    }
    const double eps = static_cast<double>(step) * eps_per_step, r = eps / eps_peak;
    const double f = r <= 1 ? r * (2 - r) : 1 - 4 * (r - 1) * (r - 1);
    const double lateral = -0.3 * eps - (r > 0.8 ? 0.5 * (eps - 0.8 * eps_peak) : 0.0);
    s << step << ',' << eps / rate_per_s << ',' << eps << ',' << lateral << ',' << eps + lateral << ','
      << p3 + q_peak * f << ',' << p3 << ',' << q_peak * f << ',' << tension + shear << ',' << tension << ',' << shear
      << '\n';
  }
  dem::write_file_atomic(out + "/stress_strain.csv", s.str());
  std::cout << "make_synthetic_cracks: " << rec.cracks.size() << " cracks of " << n_bonds << " bonds in " << 1e3 * w
            << " x " << 1e3 * h << " mm, seed " << seed << " -> " << out << "\n";
  return 0;
}
