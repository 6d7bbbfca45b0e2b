// sedrock-fig8-demo: the paper's Fig. 8 in 2D — Eq. 16 cement on a dense disk pack for
// (a) ξ = 2, (b) ξ = 0, (c) ξ = −2 at ζ = 0 and (d) ζ = 1, (e) ζ = 0, (f) ζ = −1 at ξ = 0; grain grey,
// cement black, pore white. Every panel's κ is solved (exact selection, as in the 3D library) so
// that all six reach the same porosity, that of panel (e) with a uniform 15 µm rim: the panels then
// differ only in where the cement goes. 2D power cells by brute force over all disks (≈40).
// usage: sedrock-fig8-demo OUT.png [seed]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <CLI/CLI.hpp>
#include <string>

#include "cli_options.hpp"
#include "sedrock/stages/plot.hpp"
#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/images.hpp"

using sedrock::voxel::CementParams;

namespace {
struct Disk {
  double x, y, r;  // mm
};

std::vector<Disk> dense_disks(double w, double h, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ur(0.07, 0.13), u01(0, 1);
  std::vector<Disk> d;
  double area = 0;
  while (area < 0.72 * w * h) {
    Disk k{u01(rng) * w, u01(rng) * h, ur(rng)};
    area += M_PI * k.r * k.r;
    d.push_back(k);
  }
  for (int it = 0; it < 4000; ++it) {  // relax overlaps; walls push disks inside
    std::vector<std::array<double, 2>> m(d.size(), {0, 0});
    for (std::size_t i = 0; i < d.size(); ++i) {
      for (std::size_t j = i + 1; j < d.size(); ++j) {
        const double dx = d[j].x - d[i].x, dy = d[j].y - d[i].y, dist = std::hypot(dx, dy);
        const double ov = d[i].r + d[j].r - dist;
        if (ov <= 0 || dist == 0) continue;
        const double s = 0.25 * ov / dist;
        m[i][0] -= s * dx; m[i][1] -= s * dy; m[j][0] += s * dx; m[j][1] += s * dy;
      }
      m[i][0] += 0.5 * (std::max(0.0, d[i].r - d[i].x) - std::max(0.0, d[i].x + d[i].r - w));
      m[i][1] += 0.5 * (std::max(0.0, d[i].r - d[i].y) - std::max(0.0, d[i].y + d[i].r - h));
    }
    for (std::size_t i = 0; i < d.size(); ++i) { d[i].x += m[i][0]; d[i].y += m[i][1]; }
  }
  return d;
}

struct Pixel {
  int label;       // 0 pore, 1 grain
  double gap = 0, l = 0, r = 0;  // mm, for pore pixels: owner's gap, l and radius
};

std::vector<Pixel> analyse(const std::vector<Disk>& d, double w, double h, int nx, int ny) {
  std::vector<Pixel> px(static_cast<std::size_t>(nx) * ny);
  const double hx = w / nx;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const double p[2] = {(x + 0.5) * hx, (y + 0.5) * hx};
      Pixel& q = px[static_cast<std::size_t>(y) * nx + x];
      q.label = 0;
      std::size_t owner = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < d.size(); ++i) {
        const double d2 = (p[0] - d[i].x) * (p[0] - d[i].x) + (p[1] - d[i].y) * (p[1] - d[i].y);
        if (d2 <= d[i].r * d[i].r) q.label = 1;
        if (d2 - d[i].r * d[i].r < best) { best = d2 - d[i].r * d[i].r; owner = i; }
      }
      if (q.label) continue;
      const Disk& o = d[owner];
      const double dist = std::hypot(p[0] - o.x, p[1] - o.y);
      const double u[2] = {(p[0] - o.x) / dist, (p[1] - o.y) / dist};
      double t_lo = 0, t_hi = std::numeric_limits<double>::infinity();
      auto constrain = [&](double a, double b) {
        if (a > 0) t_hi = std::min(t_hi, b / a);
        if (a < 0) t_lo = std::max(t_lo, b / a);
      };
      for (std::size_t j = 0; j < d.size(); ++j) {
        if (j == owner) continue;
        const double dx = d[j].x - o.x, dy = d[j].y - o.y;
        constrain(2 * (u[0] * dx + u[1] * dy), dx * dx + dy * dy + o.r * o.r - d[j].r * d[j].r);
      }
      constrain(u[0], w - o.x); constrain(-u[0], o.x); constrain(u[1], h - o.y); constrain(-u[1], o.y);
      q.gap = dist - o.r;
      q.l = (t_lo > t_hi || t_lo > o.r) ? 0 : std::max(0.0, t_hi - o.r);
      q.r = o.r;
    }
  return px;
}

// Smallest κ turning `need` pore pixels into cement (the 3D library's selection, in 2D).
double solve_kappa(const std::vector<Pixel>& px, double mean_r, CementParams p, std::size_t need) {
  std::vector<double> kc;
  for (const Pixel& q : px) {
    if (q.label || q.l <= 0) continue;
    const double f = std::pow(mean_r / q.r, p.xi);
    if (q.gap <= f * q.l) kc.push_back(q.gap / (f * std::pow(q.l, p.zeta)));
  }
  if (need == 0 || need > kc.size()) throw std::runtime_error("fig8: porosity not reachable");
  std::nth_element(kc.begin(), kc.begin() + (need - 1), kc.end());
  return kc[need - 1];
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"sedrock-fig8-demo: the paper's Fig. 8 in 2D, Eq. 16 cement on a dense disk pack (six panels)"};
  std::string out_png;
  std::uint64_t seed = 3;
  cli.add_option("out", out_png, "the PNG to write (e.g. fig8.png)")->required();
  cli.add_option("seed", seed, "random seed of the disk pack (default 3)");
  if (const auto rc = sedrock::app::parse_command_line(cli, argc, argv)) return *rc;
  if (out_png.empty() || out_png[0] == '-') {
    std::cerr << "sedrock-fig8-demo: the output name '" << out_png << "' looks like an option; see --help\n";
    return 2;
  }
  const double w = 1.2, h = 1.2;  // mm
  const int n = 300;              // pixels per side (4 µm)
  const auto disks = dense_disks(w, h, seed);
  double mean_r = 0;
  for (const auto& d : disks) mean_r += d.r;
  mean_r /= disks.size();
  const auto px = analyse(disks, w, h, n, n);
  // Reference: panel (e), ξ = 0, ζ = 0, κ = 0.015 mm.
  const CementParams ref{0, 0, 0.015};
  std::size_t need = 0;
  for (const Pixel& q : px)
    if (!q.label && q.gap <= sedrock::voxel::cement_increment_mm(q.r, mean_r, q.l, ref)) ++need;
  const std::array<CementParams, 6> panels{CementParams{2, 0, 0}, {0, 0, 0}, {-2, 0, 0}, {0, 1, 0}, {0, 0, 0}, {0, -1, 0}};
  const char* names[6] = {"(a) ξ = 2", "(b) ξ = 0", "(c) ξ = −2", "(d) ζ = 1", "(e) ζ = 0", "(f) ζ = −1"};
  const int gap = 8, head = 24, title = 30;
  namespace app = sedrock::app;
  app::Canvas cv(3 * n + 4 * gap, title + 2 * (n + head) + 3 * gap + 40);
  const std::string heading = "Fig. 8: cement of Eq. 16, every panel at the porosity of (e)";
  cv.text(gap, 6, heading, app::colours::black, app::Canvas::fit_scale(heading, 1.6, 3 * n + 2 * gap));
  std::size_t pore = 0;
  for (const Pixel& q : px) pore += q.label == 0;
  for (int k = 0; k < 6; ++k) {
    CementParams p = panels[k];
    p.kappa = solve_kappa(px, mean_r, p, need);
    const int ox = gap + (k % 3) * (n + gap), oy = title + gap + head + (k / 3) * (n + head + gap);
    sedrock::voxel::RgbImage im;
    im.width = n;
    im.height = n;
    im.rgb.assign(3 * static_cast<std::size_t>(n) * n, 255);
    std::size_t cement = 0;
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Pixel& q = px[static_cast<std::size_t>(y) * n + x];
        std::uint8_t label = q.label ? 1 : 0;
        if (!q.label && q.l > 0) {
          const double f = std::pow(mean_r / q.r, p.xi);
          if (q.gap <= f * q.l && q.gap / (f * std::pow(q.l, p.zeta)) <= p.kappa) label = 2;
        }
        cement += label == 2;
        im.set(x, n - 1 - y, sedrock::voxel::label_colour(label));
      }
    cv.draw_image(ox, oy, im);
    cv.rect(ox - 1, oy - 1, ox + n, oy + n, app::colours::black);
    cv.text(ox + n / 2.0, oy - 4, names[k], app::colours::black, 1.4, app::HAlign::Centre, app::VAlign::Bottom);
    std::printf("%s: kappa=%.4g mm^(1-zeta), porosity %.4f -> %.4f\n", names[k], p.kappa,
                double(pore) / (n * n), double(pore - cement) / (n * n));
  }
  const int ly = title + 2 * (n + head) + 3 * gap;
  const std::vector<app::LegendEntry> legend{{"pore", sedrock::voxel::label_colour(0)},
                                             {"grain", sedrock::voxel::label_colour(1)},
                                             {"cement", sedrock::voxel::label_colour(2)}};
  app::draw_legend(cv, gap, ly, legend);
  app::draw_scale_bar(cv, 3 * gap + app::legend_size(legend)[0], ly + 8, n / (w * 1e-3), n / 2.0);
  cv.write(out_png);
  std::printf("%zu disks, mean radius %.4f mm; wrote %s\n", disks.size(), mean_r, out_png.c_str());
  return 0;
}
