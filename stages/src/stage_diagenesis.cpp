// The diagenesis stage: voxels, Eq. 16 cement, clay, measures and images (stage_diagenesis.hpp).
#include "sedrock/stages/stage_diagenesis.hpp"

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "sedrock/stages/diagenesis_parts.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/resources.hpp"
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
#include "sedrock/voxel/nrrd.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/two_point.hpp"

namespace sedrock::app {

namespace fs = std::filesystem;

namespace {

std::string csv_s2(const voxel::TwoPointCorrelation& t) {
  std::ostringstream s;
  s.precision(10);
  s << "# two-point correlation of the pore space, zero-padded FFT; radial bins of 1 voxel\nr_m,s2\n";
  for (std::size_t i = 0; i < t.s2.size(); ++i) s << t.r_voxels[i] * t.voxel_m << "," << t.s2[i] << "\n";
  return s.str();
}

}  // namespace

std::string diagenesis_profiles_csv(const voxel::VoxelLattice& lattice, const std::array<std::vector<double>, 3>& profiles) {
  std::ostringstream s;
  s.precision(8);
  s << "# porosity of each slice normal to the axis; position = slice centre (m)\naxis,index,position_m,porosity\n";
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const auto& p = profiles[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i < p.size(); ++i) {
      s << names[a] << "," << i << "," << lattice.centre_m(a, static_cast<std::int64_t>(i)) << "," << p[i] << "\n";
    }
  }
  return s.str();
}

DiagenesisInputs prepare_diagenesis(const DiagenesisOptions& o) {
  DiagenesisInputs in;
  in.pack = dem::read_pack_csv(o.pack);
  const dem::Pack& pack = in.pack;
  if (pack.dimension != 3) throw voxel::InputError("pack: diagenesis needs a 3D pack (found a 2D one)");
  // A periodic pack brings the images of the grains that straddle its faces: the voxels and the
  // power cells near a face see the grains across it.
  const dem::Pack imaged = dem::with_periodic_images(pack);
  in.spheres.reserve(imaged.grains.size());
  for (const auto& g : imaged.grains) in.spheres.push_back({{g.x, g.y, g.z}, g.r});
  if (in.spheres.empty()) throw voxel::InputError("pack: no grains");
  voxel::Box3 domain{pack.box.lo, pack.box.hi};
  const voxel::Box3 region = o.region_m ? voxel::box_from_region(*o.region_m) : domain;
  // A bounded run is computed by tiles, never held at once: its image may exceed 2^31 voxels.
  in.lattice = voxel::make_lattice(region, o.voxel_m,
                                   o.max_memory_bytes > 0 ? std::numeric_limits<std::int64_t>::max() : voxel::kMaxVoxels);
  const double tol = 1e-9 * (domain.extent_m(0) + domain.extent_m(1) + domain.extent_m(2));
  if (!domain.contains(region, tol)) {
    std::ostringstream m;
    m << "region: [" << region.lo_m[0] << "," << region.hi_m[0] << "]x[" << region.lo_m[1] << "," << region.hi_m[1]
      << "]x[" << region.lo_m[2] << "," << region.hi_m[2] << "] m is not inside the pack box [" << domain.lo_m[0] << ","
      << domain.hi_m[0] << "]x[" << domain.lo_m[1] << "," << domain.hi_m[1] << "]x[" << domain.lo_m[2] << ","
      << domain.hi_m[2] << "] m";
    throw voxel::InputError(m.str());
  }
  std::vector<voxel::Sphere> originals;  // R̄ of Eq. 16 is over the pack's own grains, not the images
  for (const auto& g : pack.grains) originals.push_back({{g.x, g.y, g.z}, g.r});
  in.mean_radius_m = voxel::mean_radius_m(originals);
  return in;
}

Json diagenesis_summary(const DiagenesisOptions& o, const DiagenesisInputs& in, const DiagenesisMeasures& m,
                        const voxel::CementParams& cement, std::size_t hidden, const voxel::ClayStats& clay_stats) {
  const voxel::VoxelLattice& lattice = in.lattice;
  Json summary;
  summary["porosity_before"] = m.porosity_before;
  summary["porosity_after"] = m.porosity_after;
  summary["grain_fraction"] = m.grain_fraction;
  summary["cement_fraction"] = m.cement_fraction;
  summary["clay_fraction"] = m.clay_fraction;
  summary["clay_lining_voxels"] = clay_stats.lining_voxels;
  summary["clay_filling_voxels"] = clay_stats.filling_voxels;
  Json conn;
  conn["x"] = m.connected_porosity[0];
  conn["y"] = m.connected_porosity[1];
  conn["z"] = m.connected_porosity[2];
  summary["connected_porosity"] = conn;
  summary["connectivity"] = "6-connected pore voxels touching both faces normal to the axis, fraction of bulk";
  summary["specific_surface_per_m"] = m.specific_surface_per_m;
  summary["cement_enabled"] = o.cement_enabled;
  summary["kappa"] = o.cement_enabled ? Json(cement.kappa) : Json(nullptr);
  summary["kappa_unit"] = "mm^(1-zeta)";
  summary["kappa_solved"] = o.cement_enabled && o.target_porosity.has_value();
  summary["target_porosity"] = o.target_porosity ? Json(*o.target_porosity) : Json(nullptr);
  summary["xi"] = cement.xi;
  summary["zeta"] = cement.zeta;
  summary["mean_radius_m"] = in.mean_radius_m;
  summary["hidden_grains"] = hidden;
  const auto covered = voxel::region_from_box(lattice.covered_box());
  summary["region_m"] = Json(std::vector<double>(covered.begin(), covered.end()));
  summary["voxel_size_m"] = lattice.voxel_m;
  summary["dims"] = {lattice.dims[0], lattice.dims[1], lattice.dims[2]};
  summary["grains"] = in.pack.grains.size();
  summary["seed"] = o.seed;
  summary["pack"] = o.pack;
  if (!o.start_image.empty()) summary["start_image"] = o.start_image;
  summary["config"] = o.config_source;
  return summary;
}

std::int64_t tile_capacity_voxels(const DiagenesisOptions& o, const voxel::VoxelLattice& lattice, double bytes_per_voxel) {
  const double faces = 8.0 * static_cast<double>(lattice.dims[0] * lattice.dims[1] +
                                                 lattice.dims[0] * lattice.dims[2] + lattice.dims[1] * lattice.dims[2]);
  const double held = process_rss_bytes(), margin = 64.0 * 1024 * 1024;
  const double left = static_cast<double>(o.max_memory_bytes) - held - faces - margin;
  const double voxels = left / bytes_per_voxel;
  if (!(voxels >= voxel::kBlockVoxels)) {
    std::ostringstream m;
    const double mib = 1024.0 * 1024.0;
    m << "'--max-memory' " << static_cast<double>(o.max_memory_bytes) / mib << " MiB is too small: the pack and its power cells hold "
      << held / mib << " MiB, the tiles' shared faces need " << faces / mib << " MiB and a tile of one 8^3 block "
      << bytes_per_voxel * voxel::kBlockVoxels / mib << " MiB more (and " << margin / mib << " MiB of slack)";
    throw voxel::InputError(m.str());
  }
  return static_cast<std::int64_t>(std::min(voxels, 9.0e18));
}

namespace {

/// The image to start from: the spheres rasterized, or the image an earlier stage left (which must
/// be this region at this voxel size).
voxel::LabelGrid start_grid(const DiagenesisOptions& o, const std::vector<voxel::Sphere>& spheres,
                            const voxel::VoxelLattice& lattice) {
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
  return grid;
}

/// Eq. 16's cement (κ solved for the target porosity when one is asked), then the clay.
void grow_cement_and_clay(const DiagenesisOptions& o, const std::optional<voxel::CementGeometry>& geometry,
                          const std::vector<voxel::Sphere>& spheres, voxel::LabelGrid& grid, voxel::CementParams& cement,
                          voxel::ClayStats& clay_stats) {
  const double clay_total = o.clay.lining_fraction + o.clay.filling_fraction;
  if (geometry) {
    if (o.target_porosity) {
      // Clay fills exactly clay_total of the bulk after cement: cement aims at target + clay.
      const double cement_target = *o.target_porosity + clay_total;
      if (cement_target > 1) throw voxel::InputError("target_porosity: target plus clay fractions exceed 1");
      try {
        cement.kappa = voxel::solve_kappa_for_porosity(grid, *geometry, cement, cement_target);
      } catch (const voxel::InputError& e) {
        throw voxel::InputError(std::string("target_porosity: ") + e.what());
      }
    }
    voxel::apply_cement(grid, *geometry, cement);
  } else if (o.target_porosity) {
    throw voxel::InputError("target_porosity: needs cementation (remove --no-cement)");
  }
  voxel::ClayParams clay = o.clay;
  clay.seed = o.seed;
  if (clay_total > 0) clay_stats = voxel::apply_clay(grid, spheres, clay);
}

/// The measures of the final image: porosity, phase fractions, connectivity, profiles, surface.
void measure_image(const voxel::LabelVolume& vol, DiagenesisMeasures& m) {
  m.porosity_after = voxel::porosity(vol);
  m.grain_fraction = voxel::label_fraction(vol, voxel::Label::grain);
  m.cement_fraction = voxel::label_fraction(vol, voxel::Label::cement);
  m.clay_fraction = voxel::label_fraction(vol, voxel::Label::clay);
  for (int a = 0; a < 3; ++a) {
    m.connected_porosity[static_cast<std::size_t>(a)] = voxel::connected_porosity(vol, a);
    m.profiles[static_cast<std::size_t>(a)] = voxel::porosity_profile(vol, a);
  }
  m.specific_surface_per_m = voxel::specific_surface_per_m(vol);
}

/// labels.tif / .vdb / .nhdr, the sections and profiles.csv; returns the files written.
Json write_images(const DiagenesisOptions& o, const voxel::VoxelLattice& lattice, const voxel::LabelGrid& grid,
                  const voxel::LabelVolume& vol, const DiagenesisMeasures& m) {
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
  if (o.write_nrrd) {
    voxel::NrrdWriter nrrd((out / "labels.nhdr").string(), lattice);
    nrrd.write(vol);
    nrrd.commit();
    files.push_back("labels.nhdr");
    files.push_back("labels.raw");
  }
  if (o.write_png) {
    write_middle_section((out / "section_xy.png").string(), vol, 2, "labels");
    write_middle_section((out / "section_xz.png").string(), vol, 1, "labels");
    write_middle_section((out / "section_yz.png").string(), vol, 0, "labels");
    files.push_back("section_xy.png");
    files.push_back("section_xz.png");
    files.push_back("section_yz.png");
  }
  dem::write_file_atomic((out / "profiles.csv").string(), diagenesis_profiles_csv(lattice, m.profiles));
  files.push_back("profiles.csv");
  return files;
}

/// The two-point correlation S2 of the pore phase into s2.csv and the summary (skipped, and said,
/// when its padded FFT would not fit).
void write_s2(const DiagenesisOptions& o, const voxel::VoxelLattice& lattice, const voxel::LabelVolume& vol, Json& summary,
              Json& files) {
  const fs::path out(o.out);
  // The padded FFT holds about 16 bytes for each of (n + 64)^3 voxels.
  double s2_bytes = 16.0;
  for (int a = 0; a < 3; ++a) s2_bytes *= static_cast<double>(lattice.dims[a] + 64);
  const bool s2_fits = o.max_memory_bytes == 0 || s2_bytes <= static_cast<double>(o.max_memory_bytes) - process_rss_bytes();
  if (!s2_fits) {
    summary["s2_skipped"] = "its padded FFT would exceed --max-memory";
  } else if (lattice.count() <= 300LL * 300 * 300) {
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

}  // namespace

Json run_diagenesis(const DiagenesisOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<tbb::global_control> threads;
  if (o.threads > 0) {
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
  }
  const DiagenesisInputs in = prepare_diagenesis(o);
  const dem::Pack& pack = in.pack;
  const std::vector<voxel::Sphere>& spheres = in.spheres;
  const voxel::VoxelLattice& lattice = in.lattice;
  // Outputs go to a folder taken (created, locked, checked) before the long work starts.
  make_output_dir(o.out);

  std::cerr << "diagenesis: " << pack.grains.size() << " grains (" << spheres.size() - pack.grains.size()
            << " periodic images), " << lattice.dims[0] << "x" << lattice.dims[1] << "x"
            << lattice.dims[2] << " voxels of " << lattice.voxel_m * 1e6 << " um\n";
  // The power cells, once for the whole image (a tiled run shares them among its tiles).
  std::optional<voxel::CementGeometry> geometry;
  if (o.cement_enabled) geometry.emplace(spheres, power_cell_domain(pack), lattice.covered_box(), in.mean_radius_m);
  if (o.max_memory_bytes > 0) {
    const bool clay = o.clay.lining_fraction + o.clay.filling_fraction > 0;
    const std::int64_t capacity =
        tile_capacity_voxels(o, lattice, kTiledBytesPerVoxel + (clay ? kClayBytesPerVoxel : 0.0));
    if (capacity < lattice.count()) return run_diagenesis_tiled(o, in, geometry, capacity, t0);
  } else if (lattice.count() > voxel::kMaxVoxels) {
    throw voxel::InputError("region: more than 2^31 voxels; bound the memory (--max-memory) to compute it by tiles");
  }
  voxel::LabelGrid grid = start_grid(o, spheres, lattice);
  const auto before = grid.label_counts();
  const double n = static_cast<double>(lattice.count());
  DiagenesisMeasures m;
  m.porosity_before = static_cast<double>(before[0]) / n;
  voxel::CementParams cement = o.cement;
  voxel::ClayStats clay_stats;
  grow_cement_and_clay(o, geometry, spheres, grid, cement, clay_stats);
  const voxel::LabelVolume vol = grid.to_volume();
  measure_image(vol, m);
  Json summary = diagenesis_summary(o, in, m, cement, geometry ? geometry->hidden_count() : 0, clay_stats);
  Json files = write_images(o, lattice, grid, vol, m);
  if (o.write_s2) write_s2(o, lattice, vol, summary, files);
  summary["files"] = files;
  summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_summary(o.out, summary);  // adds the version
  std::cerr << "diagenesis: porosity " << m.porosity_before << " -> " << summary["porosity_after"].get<double>();
  if (o.cement_enabled) std::cerr << " (kappa " << cement.kappa << ")";
  std::cerr << ", outputs in " << o.out << "\n";
  summary["version"] = sedrock::kVersion;
  return summary;
}


}  // namespace sedrock::app
