// The diagenesis stage: voxels, Eq. 16 cement, clay, measures and images (stage_diagenesis.hpp).
#include "sedrock/stages/stage_diagenesis.hpp"

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/section_picture.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/version.hpp"
#include "sedrock/voxel/cement.hpp"
#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/two_point.hpp"

namespace sedrock::app {

namespace fs = std::filesystem;

namespace {

std::string csv_profiles(const voxel::LabelVolume& v) {
  std::ostringstream s;
  s.precision(8);
  s << "# porosity of each slice normal to the axis; position = slice centre (m)\naxis,index,position_m,porosity\n";
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto p = voxel::porosity_profile(v, a);
    for (std::size_t i = 0; i < p.size(); ++i) {
      s << names[a] << "," << i << "," << v.lattice.centre_m(a, static_cast<std::int64_t>(i)) << "," << p[i] << "\n";
    }
  }
  return s.str();
}

std::string csv_s2(const voxel::TwoPointCorrelation& t) {
  std::ostringstream s;
  s.precision(10);
  s << "# two-point correlation of the pore space, zero-padded FFT; radial bins of 1 voxel\nr_m,s2\n";
  for (std::size_t i = 0; i < t.s2.size(); ++i) s << t.r_voxels[i] * t.voxel_m << "," << t.s2[i] << "\n";
  return s.str();
}

}  // namespace

Json run_diagenesis(const DiagenesisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0) {
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
  }
  const dem::Pack pack = dem::read_pack_csv(o.pack);
  if (pack.dimension != 3) throw voxel::InputError("pack: diagenesis needs a 3D pack (found a 2D one)");
  // A periodic pack brings the images of the grains that straddle its faces: the voxels and the
  // power cells near a face see the grains across it.
  const dem::Pack imaged = dem::with_periodic_images(pack);
  std::vector<voxel::Sphere> spheres;
  spheres.reserve(imaged.grains.size());
  for (const auto& g : imaged.grains) spheres.push_back({{g.x, g.y, g.z}, g.r});
  if (spheres.empty()) throw voxel::InputError("pack: no grains");
  voxel::Box3 domain{pack.box.lo, pack.box.hi};
  const voxel::Box3 region = o.region_m ? voxel::box_from_region(*o.region_m) : domain;
  const voxel::VoxelLattice lattice = voxel::make_lattice(region, o.voxel_m);  // checks NaN, size, 2^31
  const double tol = 1e-9 * (domain.extent_m(0) + domain.extent_m(1) + domain.extent_m(2));
  if (!domain.contains(region, tol)) {
    std::ostringstream m;
    m << "region: [" << region.lo_m[0] << "," << region.hi_m[0] << "]x[" << region.lo_m[1] << "," << region.hi_m[1]
      << "]x[" << region.lo_m[2] << "," << region.hi_m[2] << "] m is not inside the pack box [" << domain.lo_m[0] << ","
      << domain.hi_m[0] << "]x[" << domain.lo_m[1] << "," << domain.hi_m[1] << "]x[" << domain.lo_m[2] << ","
      << domain.hi_m[2] << "] m";
    throw voxel::InputError(m.str());
  }
  // Outputs go to a folder taken (created, locked, checked) before the long work starts.
  make_output_dir(o.out);

  std::cerr << "diagenesis: " << pack.grains.size() << " grains (" << spheres.size() - pack.grains.size()
            << " periodic images), " << lattice.dims[0] << "x" << lattice.dims[1] << "x"
            << lattice.dims[2] << " voxels of " << lattice.voxel_m * 1e6 << " um\n";
  voxel::LabelGrid grid = o.start_image.empty() ? voxel::rasterize_spheres(spheres, lattice)
                                                : voxel::LabelGrid::read_vdb(o.start_image);
  if (!o.start_image.empty()) {
    // The image an earlier stage left: it must be this region at this voxel size.
    const auto& l = grid.lattice();
    bool same = l.dims == lattice.dims && std::abs(l.voxel_m - lattice.voxel_m) <= 1e-12 * lattice.voxel_m;
    for (int a = 0; a < 3; ++a) same = same && std::abs(l.origin_m[a] - lattice.origin_m[a]) <= 1e-9 * lattice.voxel_m;
    if (!same)
      throw voxel::InputError("start image '" + o.start_image + "' is not the region and voxel size of this stage");
  }
  const auto before = grid.label_counts();
  const double n = static_cast<double>(lattice.count());
  const double porosity_before = static_cast<double>(before[0]) / n;
  std::vector<voxel::Sphere> originals;  // R̄ of Eq. 16 is over the pack's own grains, not the images
  for (const auto& g : pack.grains) originals.push_back({{g.x, g.y, g.z}, g.r});
  const double mean_radius = voxel::mean_radius_m(originals);
  voxel::CementParams cement = o.cement;
  std::size_t hidden = 0;
  const double clay_total = o.clay.lining_fraction + o.clay.filling_fraction;
  if (o.cement_enabled) {
    const voxel::Box3 cell_domain = power_cell_domain(pack);
    voxel::CementGeometry geometry(spheres, cell_domain, lattice.covered_box(), mean_radius);
    hidden = geometry.hidden_count();
    if (o.target_porosity) {
      // Clay fills exactly clay_total of the bulk after cement: cement aims at target + clay.
      const double cement_target = *o.target_porosity + clay_total;
      if (cement_target > 1) throw voxel::InputError("target_porosity: target plus clay fractions exceed 1");
      try {
        cement.kappa = voxel::solve_kappa_for_porosity(grid, geometry, cement, cement_target);
      } catch (const voxel::InputError& e) {
        throw voxel::InputError(std::string("target_porosity: ") + e.what());
      }
    }
    voxel::apply_cement(grid, geometry, cement);
  } else if (o.target_porosity) {
    throw voxel::InputError("target_porosity: needs cementation (remove --no-cement)");
  }
  voxel::ClayStats clay_stats;
  voxel::ClayParams clay = o.clay;
  clay.seed = o.seed;
  if (clay_total > 0) clay_stats = voxel::apply_clay(grid, spheres, clay);

  const voxel::LabelVolume vol = grid.to_volume();
  Json summary;
  summary["porosity_before"] = porosity_before;
  summary["porosity_after"] = voxel::porosity(vol);
  summary["grain_fraction"] = voxel::label_fraction(vol, voxel::Label::grain);
  summary["cement_fraction"] = voxel::label_fraction(vol, voxel::Label::cement);
  summary["clay_fraction"] = voxel::label_fraction(vol, voxel::Label::clay);
  summary["clay_lining_voxels"] = clay_stats.lining_voxels;
  summary["clay_filling_voxels"] = clay_stats.filling_voxels;
  Json conn;
  conn["x"] = voxel::connected_porosity(vol, 0);
  conn["y"] = voxel::connected_porosity(vol, 1);
  conn["z"] = voxel::connected_porosity(vol, 2);
  summary["connected_porosity"] = conn;
  summary["connectivity"] = "6-connected pore voxels touching both faces normal to the axis, fraction of bulk";
  summary["specific_surface_per_m"] = voxel::specific_surface_per_m(vol);
  summary["cement_enabled"] = o.cement_enabled;
  summary["kappa"] = o.cement_enabled ? Json(cement.kappa) : Json(nullptr);
  summary["kappa_unit"] = "mm^(1-zeta)";
  summary["kappa_solved"] = o.cement_enabled && o.target_porosity.has_value();
  summary["target_porosity"] = o.target_porosity ? Json(*o.target_porosity) : Json(nullptr);
  summary["xi"] = cement.xi;
  summary["zeta"] = cement.zeta;
  summary["mean_radius_m"] = mean_radius;
  summary["hidden_grains"] = hidden;
  const auto covered = voxel::region_from_box(lattice.covered_box());
  summary["region_m"] = Json(std::vector<double>(covered.begin(), covered.end()));
  summary["voxel_size_m"] = lattice.voxel_m;
  summary["dims"] = {lattice.dims[0], lattice.dims[1], lattice.dims[2]};
  summary["grains"] = pack.grains.size();
  summary["seed"] = o.seed;
  summary["pack"] = o.pack;
  if (!o.start_image.empty()) summary["start_image"] = o.start_image;
  summary["config"] = o.config_source;

  Json files = Json::array();
  const fs::path out(o.out);
  if (o.write_tiff) {
    voxel::write_tiff((out / "labels.tif").string(), vol);
    files.push_back("labels.tif");
  }
  if (o.write_vdb) {
    grid.write_vdb((out / "labels.vdb").string());
    files.push_back("labels.vdb");
  }
  if (o.write_png) {
    write_middle_section((out / "section_xy.png").string(), vol, 2, "labels");
    write_middle_section((out / "section_xz.png").string(), vol, 1, "labels");
    write_middle_section((out / "section_yz.png").string(), vol, 0, "labels");
    files.push_back("section_xy.png");
    files.push_back("section_xz.png");
    files.push_back("section_yz.png");
  }
  dem::write_file_atomic((out / "profiles.csv").string(), csv_profiles(vol));
  files.push_back("profiles.csv");
  if (o.write_s2) {
    if (lattice.count() <= 300LL * 300 * 300) {
      const std::int64_t smallest = std::min({lattice.dims[0], lattice.dims[1], lattice.dims[2]});
      const std::int64_t max_lag = std::min<std::int64_t>(64, smallest / 2);
      const auto s2 = voxel::two_point_correlation(vol, voxel::Label::pore, max_lag);
      dem::write_file_atomic((out / "s2.csv").string(), csv_s2(s2));
      Json r_m = Json::array(), values = Json::array();
      for (std::size_t i = 0; i < s2.s2.size(); ++i) {
        r_m.push_back(s2.r_voxels[i] * s2.voxel_m);
        values.push_back(s2.s2[i]);
      }
      summary["s2"] = {{"r_m", r_m}, {"s2", values}};
      files.push_back("s2.csv");
      summary["s2_max_lag_m"] = static_cast<double>(max_lag) * lattice.voxel_m;
    } else {
      summary["s2_skipped"] = "image larger than 300^3 voxels (padded FFT memory)";
    }
  }
  summary["files"] = files;
  summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_summary(o.out, summary);  // adds the version
  std::cerr << "diagenesis: porosity " << porosity_before << " -> " << summary["porosity_after"].get<double>();
  if (o.cement_enabled) std::cerr << " (kappa " << cement.kappa << ")";
  std::cerr << ", outputs in " << o.out << "\n";
  summary["version"] = sedrock::kVersion;
  return summary;
}


}  // namespace sedrock::app
