// The transport stage: image in, permeability and formation factor out (stage_flow.hpp).
#include "sedrock/stages/stage_flow.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "sedrock/stages/openfoam_export.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/plot.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/vtk_image.hpp"

namespace sedrock::app {

namespace fs = std::filesystem;

namespace {

constexpr double kDarcyM2 = 9.869233e-13;  // 1 D in m²
const char* const kAxis[3] = {"x", "y", "z"};

/// MemAvailable of /proc/meminfo in bytes (0 if unknown).
double available_memory_bytes() {
  std::ifstream f("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (f >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024.0;
  return 0;
}

std::string gib(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

/// Refuse work that needs more than the bound (the option, else 90% of the available memory).
void check_memory(double needed, const FlowOptions& o, const std::string& what,
                  const std::string& advice = "take a smaller --region or a coarser --voxel") {
  const double bound = o.max_memory_bytes > 0 ? o.max_memory_bytes : 0.9 * available_memory_bytes();
  if (bound > 0 && needed > bound)
    throw voxel::InputError("image: " + what + " needs about " + gib(needed) + ", more than the " + gib(bound) +
                            (o.max_memory_bytes > 0 ? " of 'flow.max_memory_bytes'" : " this machine has available") +
                            "; " + advice);
}

/// The label image of the stage, and which lateral axes are periodic (a pack's periodic axes that
/// the region spans whole).
struct Sample {
  voxel::LabelVolume volume;
  std::array<bool, 3> periodic{false, false, false};
  std::string source;
};

/// The voxel index range [lo, hi) of `region` in `lattice` (rounded to the nearest voxel face).
std::array<std::int64_t, 6> voxel_range(const voxel::VoxelLattice& l, const std::array<double, 6>& r) {
  std::array<std::int64_t, 6> v{};
  for (int a = 0; a < 3; ++a) {
    const double lo = (r[2 * a] - l.origin_m[a]) / l.voxel_m, hi = (r[2 * a + 1] - l.origin_m[a]) / l.voxel_m;
    v[2 * a] = std::llround(lo);
    v[2 * a + 1] = std::llround(hi);
    if (!(r[2 * a + 1] > r[2 * a]))
      throw voxel::InputError(std::string("region: ") + kAxis[a] + "1 must be above " + kAxis[a] + "0");
    if (v[2 * a] < 0 || v[2 * a + 1] > l.dims[a] || v[2 * a + 1] - v[2 * a] < 1) {
      std::ostringstream m;
      m << "region: " << kAxis[a] << " [" << r[2 * a] << ", " << r[2 * a + 1] << "] m is not inside the image's ["
        << l.origin_m[a] << ", " << l.origin_m[a] + l.dims[a] * l.voxel_m << "] m (or holds no whole voxel)";
      throw voxel::InputError(m.str());
    }
  }
  return v;
}

/// Every voxel of `v` split into n³ voxels of edge h/n (the same geometry, finer).
voxel::LabelVolume refined(const voxel::LabelVolume& v, int n) {
  voxel::LabelVolume r;
  r.lattice = v.lattice;
  r.lattice.voxel_m = v.lattice.voxel_m / n;
  for (int a = 0; a < 3; ++a) r.lattice.dims[a] = v.lattice.dims[a] * n;
  r.labels.resize(static_cast<std::size_t>(r.lattice.count()));
  for (std::int64_t k = 0; k < r.lattice.dims[2]; ++k)
    for (std::int64_t j = 0; j < r.lattice.dims[1]; ++j)
      for (std::int64_t i = 0; i < r.lattice.dims[0]; ++i) r.labels[r.index(i, j, k)] = v.at(i / n, j / n, k / n);
  return r;
}

Sample load_sample_voxels(const FlowOptions& o);

Sample load_sample(const FlowOptions& o) {
  Sample s = load_sample_voxels(o);
  if (o.refine > 1) {
    check_memory(static_cast<double>(s.volume.lattice.count()) * std::pow(o.refine, 3), o,
                 "refining the image " + std::to_string(o.refine) + " times");
    s.volume = refined(s.volume, o.refine);
  }
  return s;
}

Sample load_sample_voxels(const FlowOptions& o) {
  Sample s;
  if (!o.image.empty()) {
    s.source = o.image;
    voxel::VoxelLattice l = voxel::read_tiff_lattice(o.image);
    if (o.voxel_m) l.voxel_m = *o.voxel_m;
    if (!(l.voxel_m > 0))
      throw voxel::InputError("voxel: '" + o.image + "' has no voxel size (no sedrock_voxel_m, no ImageJ spacing); give --voxel");
    const std::array<double, 6> whole{l.origin_m[0], l.origin_m[0] + l.dims[0] * l.voxel_m, l.origin_m[1],
                                      l.origin_m[1] + l.dims[1] * l.voxel_m, l.origin_m[2],
                                      l.origin_m[2] + l.dims[2] * l.voxel_m};
    const auto range = voxel_range(l, o.region_m ? *o.region_m : whole);
    check_memory(static_cast<double>(l.count()), o, "reading '" + o.image + "'");
    voxel::LabelVolume full = voxel::read_tiff(o.image);
    full.lattice.voxel_m = l.voxel_m;
    voxel::check_labels(full, o.image);
    voxel::LabelVolume& v = s.volume;
    v.lattice.voxel_m = l.voxel_m;
    for (int a = 0; a < 3; ++a) {
      v.lattice.dims[a] = range[2 * a + 1] - range[2 * a];
      v.lattice.origin_m[a] = l.origin_m[a] + range[2 * a] * l.voxel_m;
    }
    if (v.lattice.dims == full.lattice.dims) {
      v.labels = std::move(full.labels);
    } else {
      v.labels.resize(static_cast<std::size_t>(v.lattice.count()));
      for (std::int64_t k = 0; k < v.lattice.dims[2]; ++k)
        for (std::int64_t j = 0; j < v.lattice.dims[1]; ++j)
          for (std::int64_t i = 0; i < v.lattice.dims[0]; ++i)
            v.labels[v.index(i, j, k)] = full.at(i + range[0], j + range[2], k + range[4]);
    }
    for (int a = 0; a < 3; ++a) s.periodic[a] = o.image_periodic[a] && range[2 * a] == 0 && range[2 * a + 1] == l.dims[a];
    return s;
  }
  s.source = o.pack;
  const dem::Pack pack = dem::read_pack_csv(o.pack);
  if (pack.dimension != 3) throw voxel::InputError("pack: the flow stage needs a 3D pack (found a 2D one)");
  if (pack.grains.empty()) throw voxel::InputError("pack: no grains");
  const std::array<double, 6> box{pack.box.lo[0], pack.box.hi[0], pack.box.lo[1], pack.box.hi[1], pack.box.lo[2], pack.box.hi[2]};
  const std::array<double, 6> r = o.region_m ? *o.region_m : box;
  const double h = *o.voxel_m;
  for (int a = 0; a < 3; ++a) {
    const double tol = 1e-9 * (box[1] - box[0] + box[3] - box[2] + box[5] - box[4]);
    if (!(r[2 * a + 1] > r[2 * a])) throw voxel::InputError(std::string("region: ") + kAxis[a] + "1 must be above " + kAxis[a] + "0");
    if (r[2 * a] < box[2 * a] - tol || r[2 * a + 1] > box[2 * a + 1] + tol) {
      std::ostringstream m;
      m << "region: " << kAxis[a] << " [" << r[2 * a] << ", " << r[2 * a + 1] << "] m is not inside the pack box ["
        << box[2 * a] << ", " << box[2 * a + 1] << "] m";
      throw voxel::InputError(m.str());
    }
    // A periodic axis of the pack stays periodic when the region spans its whole period.
    s.periodic[a] = pack.periodic[a] && std::abs(r[2 * a] - box[2 * a]) < 0.5 * h &&
                    std::abs(r[2 * a + 1] - box[2 * a + 1]) < 0.5 * h;
  }
  check_voxel_size(r, h, "voxel");
  const voxel::VoxelLattice lattice = voxel::make_lattice(voxel::box_from_region(r), h);
  check_memory(2.0 * static_cast<double>(lattice.count()), o, "rasterizing '" + o.pack + "'");
  s.volume = voxel::rasterize_spheres(spheres_of(pack), lattice).to_volume();
  return s;
}

/// The speed on the section through the middle of the sample normal to `axis`, log10-coloured
/// over three decades below its maximum, solid grey, with a colour bar in m/s.
void write_speed_png(const voxel::LabelVolume& v, const std::vector<float>& velocity, double scale_m_s, int axis,
                     const std::string& path) {
  const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
  constexpr Colour kSolid{150, 150, 150};
  const auto& d = v.lattice.dims;
  const std::int64_t mid = d[axis] / 2;
  const int w = static_cast<int>(d[a]), hgt = static_cast<int>(d[b]);
  const int px = std::max(1, std::min(16, 480 / std::max(w, hgt)));
  std::vector<double> speed(static_cast<std::size_t>(w) * hgt, 0.0);
  std::vector<std::uint8_t> labels(speed.size(), 0);
  double vmax = 0;
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      std::int64_t c[3];
      c[axis] = mid;
      c[a] = x;
      c[b] = y;
      const std::size_t n = v.index(c[0], c[1], c[2]);
      labels[static_cast<std::size_t>(y) * w + x] = v.labels[n];
      const double s = scale_m_s * std::sqrt(double(velocity[3 * n]) * velocity[3 * n] +
                                             double(velocity[3 * n + 1]) * velocity[3 * n + 1] +
                                             double(velocity[3 * n + 2]) * velocity[3 * n + 2]);
      speed[static_cast<std::size_t>(y) * w + x] = s;
      vmax = std::max(vmax, s);
    }
  const int margin = 40, bar = 24, bar_labels = 110;
  std::ostringstream title;
  title.precision(3);
  title << "speed |u|, flow along " << kAxis[axis] << ", section " << kAxis[axis] << " = "
        << (v.lattice.origin_m[axis] + (mid + 0.5) * v.lattice.voxel_m) * 1e3 << " mm";
  std::ostringstream axes;
  axes << kAxis[a] << " right, " << kAxis[b] << " up; " << w << " x " << hgt << " voxels of "
       << v.lattice.voxel_m * 1e6 << " µm";
  const int map_w = w * px, map_h = hgt * px;
  const int width = std::max(margin + map_w + 20 + bar + bar_labels, 360);
  Canvas cv(width, margin + map_h + 90);
  const double lo = std::log10(std::max(vmax, 1e-300)) - 3.0;
  for (int y = 0; y < hgt; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t label = labels[static_cast<std::size_t>(y) * w + x];
      const double s = speed[static_cast<std::size_t>(y) * w + x];
      const Colour col = label != 0 ? kSolid
                                    : (s <= 0 ? colours::white : colours::ramp((std::log10(s) - lo) / 3.0));
      const int y0 = margin + (hgt - 1 - y) * px;  // b points up
      cv.fill_rect(margin + x * px, y0, margin + x * px + px - 1, y0 + px - 1, col);
    }
  cv.rect(margin - 1, margin - 1, margin + map_w, margin + map_h, colours::black);
  cv.text(margin, 12, title.str(), colours::black, Canvas::fit_scale(title.str(), 1.3, width - margin - 10));
  cv.text(margin, margin + map_h + 8, axes.str(), colours::black, Canvas::fit_scale(axes.str(), 1, width - margin - 10));
  draw_scale_bar(cv, margin, margin + map_h + 38, px / v.lattice.voxel_m, map_w / 3.0);
  const int lx = margin + map_w / 2;
  const std::vector<LegendEntry> legend{{"solid", kSolid}, {"pore, no flow", colours::white}};
  if (lx + legend_size(legend)[0] < width) draw_legend(cv, lx, margin + map_h + 28, legend);
  if (vmax > 0)
    draw_colour_bar(cv, margin + map_w + 20, margin + 8, margin + map_w + 20 + bar - 1, margin + map_h - 1,
                    std::pow(10.0, lo), vmax, AxisScale::Log10, "|u| (m/s)");
  cv.write(path);
}

Json axis_object() { return Json::object(); }

}  // namespace

bool flow_converged(const Json& s) {
  for (const char* kind : {"flow", "conduction"})
    if (s.contains("converged") && s["converged"].contains(kind))
      for (const auto& [axis, ok] : s["converged"][kind].items())
        if (!ok.get<bool>()) return false;
  return true;
}

double flow_memory_bytes(const FlowOptions& o, const std::array<std::int64_t, 3>& dims, double porosity) {
  const double n_vox = double(dims[0]) * double(dims[1]) * double(dims[2]);
  // The largest solve (the reservoirs add their layers). The reservoirs are part of the geometry:
  // `reservoir_layers` counts layers of the image's voxels, so that --refine splits them as it
  // splits the sample and the reservoirs keep their thickness in metres (a reservoir that thins
  // with the refinement changes the inflow's lateral spreading, and k with it: 1.6% between 4 and
  // 16 layers at --refine 2 on the cemented rock). `dims` are the refined image's.
  const int solve_layers = o.periodic ? 0 : o.reservoir_layers * o.refine;
  double needed = 0;
  for (int axis : o.axes) {
    const double area = n_vox / double(dims[std::size_t(axis)]);
    const double extra = 2.0 * solve_layers * area;
    double bytes = double(voxel::stokes_memory_bytes(std::int64_t(porosity * n_vox + extra), std::int64_t(n_vox + extra)));
    if (o.conduction_enabled)
      bytes = std::max(bytes, double(voxel::conduction_memory_bytes(std::int64_t(porosity * n_vox), std::int64_t(n_vox))));
    needed = std::max(needed, bytes);
  }
  return needed + n_vox * (o.write_velocity || o.write_png ? 13.0 : 1.0);  // the image, and the velocity field
}

void check_flow_memory(const FlowOptions& o, const std::array<std::int64_t, 3>& dims, double porosity,
                       const std::string& advice) {
  check_memory(flow_memory_bytes(o, dims, porosity), o,
               "the flow solve of " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                   std::to_string(dims[2]) + " voxels",
               advice);
}

namespace {

/// The per-axis results of a run (objects keyed "x", "y", "z" for the axes run) and its files.
struct FlowResults {
  Json k_m2 = axis_object(), k_d = axis_object(), ff = axis_object(), archie = axis_object(), conn = axis_object();
  Json conv_f = axis_object(), conv_c = axis_object(), it_f = axis_object(), it_c = axis_object(), res_f = axis_object(),
       res_c = axis_object(), re = axis_object(), q_json = axis_object(), umax = axis_object(), nodes = axis_object(),
       desc_f = axis_object(), desc_c = axis_object(), messages = axis_object(), tortuosity = axis_object(),
       tau = axis_object();
  Json files = Json::array();
};

/// The Stokes solve along `axis`: k, its convergence history, the velocity field and the speed
/// picture; `elapsed` gives the run's seconds so far (for the progress line).
void flow_along(const FlowOptions& o, const voxel::LabelVolume& v, const voxel::TransportBoundaries& bounds, int axis,
                const std::function<double()>& elapsed, FlowResults& res) {
  const double h = v.lattice.voxel_m;
  const fs::path out(o.out);
  const std::string ax = kAxis[axis];
  voxel::StokesOptions so = o.stokes;
  so.threads = o.threads;
  so.keep_velocity = o.write_velocity || o.write_png;
  double last_print = -1e9;
  double first_residual = 0;
  std::ostringstream history;  // convergence_{axis}.csv: every check
  history.precision(10);
  history << "# sedrock-flow: k at every convergence check along " << ax << "\nstep,elapsed_s,k_m2,residual\n";
  so.progress = [&](long step, double k, double residual) {
    if (first_residual == 0) first_residual = residual;
    const double t = elapsed();
    history << step << "," << t << "," << k * h * h << "," << residual << "\n";
    if (t - last_print >= 10.0) {
      last_print = t;
      // Time left from the residual's decay so far (geometric in the steps).
      double eta = -1;
      if (residual > so.tolerance && residual < first_residual && step > so.check_every)
        eta = t * std::log(residual / so.tolerance) / std::log(first_residual / residual);
      print_progress("flow " + ax, step, "residual", residual, so.tolerance, t, eta);
      (void)k;
    }
    return true;
  };
  const voxel::StokesResult r = voxel::solve_stokes(v, axis, bounds, so);
  if (r.percolates) {
    dem::write_file_atomic((out / ("convergence_" + ax + ".csv")).string(), history.str());
    res.files.push_back("convergence_" + ax + ".csv");
  }
  res.desc_f[ax] = voxel::describe_boundaries(bounds, axis, true);
  const double k = r.permeability_voxel2 * h * h;
  res.k_m2[ax] = k;
  res.k_d[ax] = k / kDarcyM2;
  res.conv_f[ax] = r.converged;
  res.it_f[ax] = r.steps;
  res.tau[ax] = r.percolates ? Json(r.tau) : Json(nullptr);
  res.res_f[ax] = r.residual;
  res.nodes[ax] = r.nodes;
  if (!r.message.empty()) res.messages[ax] = r.message;
  // The velocity field at the stated gradient: q = k G / μ (superficial), Re = ρ q √k / μ.
  const double q = k * o.pressure_gradient_pa_per_m / o.viscosity_pa_s;
  res.q_json[ax] = q;
  res.umax[ax] = r.superficial_velocity > 0 ? q * r.max_speed / r.superficial_velocity : 0.0;
  res.re[ax] = o.density_kg_m3 * q * std::sqrt(k) / o.viscosity_pa_s;
  std::cerr << "flow " << ax << ": k = " << k << " m^2 (" << k / kDarcyM2 * 1e3 << " mD), " << r.steps << " steps"
            << (r.converged ? "" : " -- NOT CONVERGED") << (r.message.empty() ? "" : " (" + r.message + ")") << "\n";
  if (!r.velocity.empty()) {
    if (o.write_velocity) {
      std::vector<float> u(r.velocity.size());
      for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<float>(r.velocity[i] * q);
      voxel::write_vti((out / ("velocity_" + ax + ".vti")).string(), v, u, "velocity_m_per_s");
      res.files.push_back("velocity_" + ax + ".vti");
    }
    if (o.write_png) {
      write_speed_png(v, r.velocity, q, axis, (out / ("speed_" + ax + ".png")).string());
      res.files.push_back("speed_" + ax + ".png");
    }
  }
}

/// The conduction solve along `axis`: the formation factor, Archie's exponent and the tortuosity.
void conduction_along(const FlowOptions& o, const voxel::LabelVolume& v, const voxel::TransportBoundaries& bounds, int axis,
                      double phi, FlowResults& res) {
  const std::string ax = kAxis[axis];
  voxel::ConductionOptions co = o.conduction;
  co.threads = o.threads;
  const voxel::ConductionResult c = voxel::solve_conduction(v, axis, bounds, co);
  res.desc_c[ax] = voxel::describe_boundaries(bounds, axis, false);
  res.ff[ax] = std::isfinite(c.formation_factor) ? Json(c.formation_factor) : Json(nullptr);
  res.archie[ax] = std::isfinite(c.formation_factor) && phi > 0 && phi < 1 ? Json(-std::log(c.formation_factor) / std::log(phi))
                                                                          : Json(nullptr);
  res.tortuosity[ax] = std::isfinite(c.formation_factor) ? Json(c.formation_factor * phi) : Json(nullptr);
  res.conv_c[ax] = c.converged;
  res.it_c[ax] = c.iterations;
  res.res_c[ax] = c.residual;
  if (!c.message.empty()) res.messages[ax + "_conduction"] = c.message;
  std::cerr << "flow " << ax << ": F = " << c.formation_factor << ", " << c.iterations << " CG iterations"
            << (c.converged ? "" : " -- NOT CONVERGED") << "\n";
}

/// sedrock-flow's summary.json (keys: docs/transport.md).
Json flow_summary(const FlowOptions& o, const Sample& sample, double phi, int solve_layers, const FlowResults& res,
                  const Json& foam, double seconds) {
  const voxel::LabelVolume& v = sample.volume;
  const double h = v.lattice.voxel_m;
  Json summary;
  summary["app"] = "sedrock-flow";
  summary["permeability_m2"] = res.k_m2;
  summary["permeability_darcy"] = res.k_d;
  summary["formation_factor"] = o.conduction_enabled ? res.ff : Json(nullptr);
  summary["archie_exponent"] = o.conduction_enabled ? res.archie : Json(nullptr);
  summary["tortuosity_factor"] = o.conduction_enabled ? res.tortuosity : Json(nullptr);
  summary["porosity"] = phi;
  summary["connected_porosity"] = res.conn;
  summary["connectivity"] = "6-connected pore voxels touching both faces normal to the axis, fraction of bulk";
  summary["converged"] = {{"flow", res.conv_f}, {"conduction", res.conv_c}};
  summary["iterations"] = {{"flow", res.it_f}, {"conduction", res.it_c}};
  summary["iterations_unit"] = {{"flow", "lattice Boltzmann steps"}, {"conduction", "conjugate-gradient iterations"}};
  summary["residual"] = {{"flow", res.res_f}, {"conduction", res.res_c}};
  summary["residual_meaning"] = {{"flow", "relative change of k over the last check interval"},
                                 {"conduction", "relative residual of the linear system"}};
  summary["messages"] = res.messages;
  std::ostringstream method;
  method << "flow: TRT lattice Boltzmann, D3Q19, linear (Stokes) equilibrium, half-way bounce-back on voxel faces, "
            "body force; tau+ = ";
  if (o.stokes.tau) method << *o.stokes.tau;
  else
    method << "auto (nu = (tau+ - 1/2)/3 = " << voxel::kAutoTauFactor << " r_h^2 / L in voxels, tau+ in ["
           << voxel::kAutoTauMin << ", " << voxel::kAutoTauMax << "]; tau_plus)";
  method << ", magic = " << o.stokes.magic
         << "; conduction: finite volumes on pore voxels, Jacobi-preconditioned conjugate gradients";
  summary["method"] = method.str();
  summary["tau_plus"] = res.tau;
  summary["solid"] = "grain, cement and clay are solid: impermeable and insulating (clay microporosity and surface "
                     "conduction are not modelled)";
  Json lateral = axis_object();
  for (int a = 0; a < 3; ++a) lateral[kAxis[a]] = o.periodic || sample.periodic[a] ? "periodic" : "sealed (no-slip, insulating)";
  summary["boundaries"] = {{"mode", o.periodic ? "periodic" : "reservoirs"},
                           {"reservoir_layers", o.periodic ? Json(nullptr) : Json(o.reservoir_layers)},
                           {"reservoir_thickness_m",
                            o.periodic ? Json(nullptr) : Json(solve_layers * v.lattice.voxel_m)},
                           {"faces", lateral},
                           {"flow", res.desc_f},
                           {"conduction", res.desc_c}};
  summary["fluid"] = {{"viscosity_pa_s", o.viscosity_pa_s},
                      {"density_kg_m3", o.density_kg_m3},
                      {"pressure_gradient_pa_per_m", o.pressure_gradient_pa_per_m}};
  summary["superficial_velocity_m_per_s"] = res.q_json;
  summary["max_speed_m_per_s"] = res.umax;
  summary["reynolds_number"] = res.re;
  summary["reynolds_number_definition"] = "density * superficial velocity * sqrt(k) / viscosity";
  summary["fluid_nodes"] = res.nodes;
  summary["voxel_size_m"] = h;
  summary["dims"] = {v.lattice.dims[0], v.lattice.dims[1], v.lattice.dims[2]};
  const auto covered = voxel::region_from_box(v.lattice.covered_box());
  summary["region_m"] = Json(std::vector<double>(covered.begin(), covered.end()));
  summary[o.image.empty() ? "pack" : "image"] = sample.source;
  summary["threads"] = o.threads;
  summary["config"] = o.config_source;
  summary["refine"] = o.refine;
  summary["openfoam"] = foam;
  summary["files"] = res.files;
  summary["wall_seconds"] = seconds;
  return summary;
}

}  // namespace

Json run_flow(const FlowOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  Sample sample = load_sample(o);
  const voxel::LabelVolume& v = sample.volume;
  const double h = v.lattice.voxel_m;
  const double phi = voxel::porosity(v);
  check_flow_memory(o, v.lattice.dims, phi);  // before any allocation
  const int solve_layers = o.periodic ? 0 : o.reservoir_layers * o.refine;  // layers of the refined voxels
  make_output_dir(o.out);
  std::cerr << "flow: " << v.lattice.dims[0] << "x" << v.lattice.dims[1] << "x" << v.lattice.dims[2] << " voxels of "
            << h * 1e6 << " um, porosity " << phi << ", " << (o.periodic ? "periodic cell" : "between reservoirs")
            << "\n";

  voxel::TransportBoundaries bounds;
  bounds.periodic = o.periodic;
  bounds.lateral_periodic = sample.periodic;
  bounds.reservoir_layers = o.periodic ? o.reservoir_layers : solve_layers;  // unused when periodic

  FlowResults res;
  for (int axis = 0; axis < 3; ++axis) res.conn[kAxis[axis]] = voxel::connected_porosity(v, axis);
  for (int axis : o.axes) {
    flow_along(o, v, bounds, axis, elapsed, res);
    if (o.conduction_enabled) conduction_along(o, v, bounds, axis, phi, res);
  }
  Json foam = nullptr;
  if (!o.export_openfoam.empty()) {
    foam = export_openfoam_case(v, o, bounds, res.k_m2);
    std::cerr << "flow: OpenFOAM case in " << o.export_openfoam << " (run its Allrun [NP])\n";
  }

  const Json summary = flow_summary(o, sample, phi, solve_layers, res, foam, elapsed());
  write_summary(o.out, summary);
  return summary;
}

}  // namespace sedrock::app
