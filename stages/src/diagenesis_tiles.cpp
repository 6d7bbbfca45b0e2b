// The diagenesis of an image larger than memory, tile by tile (diagenesis_parts.hpp,
// docs/voxel.md "Images larger than memory").
//
// Every voxel's label depends only on its centre, the grains and the power cells: a tile's lattice
// keeps the whole image's origin and indices (VoxelLattice::first), so rasterizing and cementing a
// tile gives the whole image's labels there, to the bit. The power cells are built once for the
// whole image. A κ solved for a target porosity is the k-th smallest critical κ over the whole
// image, found in two passes over the tiles (voxel::KthSmallest). The clay's flakes arrive in
// time and see none before them (voxel::ClayModel): a tile grown by the clay's halo gives the whole
// image's clay, and its cuts take two passes each (voxel::apply_clay_by_tiles). The measures are gathered by
// voxel::TiledMeasures. The labels go to labels.raw as each tile is done; the middle sections
// are cut from the tiles that hold them.
#include <functional>
#include <iostream>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/stages/diagenesis_parts.hpp"
#include "sedrock/stages/resources.hpp"
#include "sedrock/stages/section_picture.hpp"
#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/nrrd.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/tiles.hpp"

namespace sedrock::app {

namespace {

/// The whole image's middle section normal to `axis`, gathered from the tiles that hold it.
struct Section {
  int axis = 2;
  std::int64_t index = 0;  ///< the whole image's slice index (dims / 2, as write_middle_section)
  voxel::LabelVolume slice;

  Section(const voxel::VoxelLattice& whole, int a) : axis(a), index(whole.dims[a] / 2) {
    slice.lattice = whole;
    slice.lattice.dims[a] = 1;
    slice.lattice.first[a] = whole.first[a] + index;
    slice.labels.assign(static_cast<std::size_t>(slice.lattice.count()), 0);
  }
  void take(const voxel::LabelVolume& tile) {
    const auto& f = tile.lattice.first;
    const auto& d = tile.lattice.dims;
    const std::int64_t local = slice.lattice.first[axis] - f[axis];
    if (local < 0 || local >= d[axis]) return;
    for (std::int64_t k = 0; k < d[2]; ++k)
      for (std::int64_t j = 0; j < d[1]; ++j)
        for (std::int64_t i = 0; i < d[0]; ++i) {
          const std::int64_t q[3] = {i, j, k};
          if (q[axis] != local) continue;
          std::int64_t g[3] = {f[0] + i - slice.lattice.first[0], f[1] + j - slice.lattice.first[1],
                               f[2] + k - slice.lattice.first[2]};
          g[axis] = 0;
          slice.labels[slice.index(g[0], g[1], g[2])] = tile.at(i, j, k);
        }
  }
};

/// κ for the target porosity (plus the clay to come): the k-th smallest critical κ of the whole
/// image, in two passes over the tiles.
double solve_kappa_by_tiles(const DiagenesisOptions& o, const DiagenesisInputs& in, const voxel::CementGeometry& geometry,
                            const voxel::TilePlan& plan, double clay_total,
                            const std::function<void(const char*, std::int64_t)>& progress) {
  const voxel::VoxelLattice& whole = in.lattice;
  voxel::KthSmallest kth;
  voxel::CementParams p = o.cement;
  p.kappa = 0;
  // One pass over the tiles: every voxel's critical κ offered to `kth`; the pore voxels counted.
  auto pass = [&](const char* name) {
    std::int64_t pores = 0;
    for (std::int64_t t = 0; t < plan.tiles(); ++t) {
      const voxel::LabelGrid grid = voxel::rasterize_spheres(in.spheres, voxel::tile_lattice(whole, plan, t));
      pores += grid.label_counts()[0];
      for (double kc : voxel::critical_kappas(grid, geometry, p)) kth.offer(kc);
      progress(name, t);
    }
    return pores;
  };
  const double phi0 = static_cast<double>(pass("kappa, pass 1:")) / static_cast<double>(whole.count());
  try {
    // Clay fills exactly clay_total of the bulk after cement: cement aims at target + clay.
    const double cement_target = *o.target_porosity + clay_total;
    if (cement_target > 1) throw voxel::InputError("target plus clay fractions exceed 1");
    const std::int64_t need = voxel::kappa_rank_for_porosity(phi0, whole.count(), cement_target);
    voxel::check_kappa_rank(need, kth.count(), phi0, whole.count(), p, cement_target);
    if (need <= 0) return 0;  // the porosity is at the target already
    kth.choose(need);
    pass("kappa, pass 2:");
    return kth.result();
  } catch (const voxel::InputError& e) {
    throw voxel::InputError(std::string("target_porosity: ") + e.what());
  }
}

}  // namespace

Json run_diagenesis_tiled(const DiagenesisOptions& o, const DiagenesisInputs& in,
                          const std::optional<voxel::CementGeometry>& geometry, std::int64_t max_tile_voxels,
                          std::chrono::steady_clock::time_point t0) {
  const voxel::VoxelLattice& whole = in.lattice;
  if (!o.start_image.empty()) throw voxel::InputError("'--max-memory': a start image is read whole; this image needs tiles");
  if (o.target_porosity && !geometry) throw voxel::InputError("target_porosity: needs cementation (remove --no-cement)");
  const double clay_total = o.clay.lining_fraction + o.clay.filling_fraction;
  voxel::ClayParams clay_params = o.clay;
  clay_params.seed = o.seed;
  std::optional<voxel::ClayModel> clay;
  if (clay_total > 0) clay.emplace(whole, in.spheres, clay_params);
  // With clay, a tile's window (the tile and the clay's halo) is what must fit.
  const voxel::TilePlan plan = clay ? voxel::plan_tiles_with_halo(whole, max_tile_voxels, clay->halo_voxels())
                                    : voxel::plan_tiles(whole, max_tile_voxels);
  const std::int64_t tiles = plan.tiles();
  std::cerr << "diagenesis: " << whole.count() << " voxels in " << tiles << " tiles of up to " << plan.tile_dims[0] << "x"
            << plan.tile_dims[1] << "x" << plan.tile_dims[2] << " (--max-memory "
            << static_cast<double>(o.max_memory_bytes) / (1024.0 * 1024 * 1024) << " GiB)\n";
  const double n = static_cast<double>(whole.count());
  double last_report_s = -1e300;
  auto progress = [&](const char* pass, std::int64_t t) {  // every 10 s, and at each pass's end
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t + 1 < tiles && s - last_report_s < 10) return;
    last_report_s = s;
    std::cerr << "[tiles] " << pass << " tile " << t + 1 << " of " << tiles << "  elapsed " << static_cast<long>(s) << " s\n";
  };

  voxel::CementParams cement = o.cement;
  if (o.target_porosity) cement.kappa = solve_kappa_by_tiles(o, in, *geometry, plan, clay_total, progress);

  // The image, tile by tile: rasterize, cement, measure, write.
  voxel::TiledMeasures measures(whole, plan);
  const std::filesystem::path out(o.out);
  voxel::NrrdWriter nrrd((out / "labels.nhdr").string(), whole);
  std::vector<Section> sections;
  if (o.write_png)
    for (int a : {2, 1, 0}) sections.emplace_back(whole, a);
  std::int64_t pores_before = 0;
  auto finish_tile = [&](std::int64_t t, const voxel::LabelVolume& vol) {
    measures.add(t, vol);
    nrrd.write(vol);
    for (auto& s : sections) s.take(vol);
    progress("image:", t);
  };
  voxel::ClayStats clay_stats;
  if (clay) {
    // Each pass builds a tile's window again: rasterized and cemented (the core's pores before the
    // cement counted in the last pass).
    auto window = [&](std::int64_t t, const voxel::IndexBox& box, bool last_pass) {
      voxel::LabelGrid grid = voxel::rasterize_spheres(in.spheres, voxel::box_lattice(whole, box));
      if (last_pass) {
        const voxel::IndexBox core = voxel::index_box(voxel::tile_lattice(whole, plan, t));
        const voxel::LabelVolume raw = grid.to_volume();
        for (std::int64_t k = core.lo[2]; k < core.hi[2]; ++k)
          for (std::int64_t j = core.lo[1]; j < core.hi[1]; ++j)
            for (std::int64_t i = core.lo[0]; i < core.hi[0]; ++i)
              pores_before += raw.labels[box.local(i, j, k)] == static_cast<std::uint8_t>(voxel::Label::pore);
      }
      if (geometry) voxel::apply_cement(grid, *geometry, cement);
      return grid.to_volume();
    };
    clay_stats = voxel::apply_clay_by_tiles(*clay, plan, window, finish_tile, progress);
  } else {
    for (std::int64_t t = 0; t < tiles; ++t) {
      voxel::LabelGrid grid = voxel::rasterize_spheres(in.spheres, voxel::tile_lattice(whole, plan, t));
      pores_before += grid.label_counts()[0];
      if (geometry) voxel::apply_cement(grid, *geometry, cement);
      finish_tile(t, grid.to_volume());
    }
  }
  nrrd.commit();

  DiagenesisMeasures m;
  m.porosity_before = static_cast<double>(pores_before) / n;
  m.porosity_after = measures.porosity();
  m.grain_fraction = measures.label_fraction(voxel::Label::grain);
  m.cement_fraction = measures.label_fraction(voxel::Label::cement);
  m.clay_fraction = measures.label_fraction(voxel::Label::clay);
  for (int a = 0; a < 3; ++a) {
    m.connected_porosity[static_cast<std::size_t>(a)] = measures.connected_porosity(a);
    m.profiles[static_cast<std::size_t>(a)] = measures.porosity_profile(a);
  }
  m.specific_surface_per_m = measures.specific_surface_per_m();
  Json summary = diagenesis_summary(o, in, m, cement, geometry ? geometry->hidden_count() : 0, clay_stats);
  Json files = Json::array({"labels.nhdr", "labels.raw"});
  for (const auto& s : sections) {
    static constexpr const char* kName[3] = {"section_yz.png", "section_xz.png", "section_xy.png"};
    write_middle_section((out / kName[s.axis]).string(), s.slice, s.axis, "labels");
    files.push_back(kName[s.axis]);
  }
  dem::write_file_atomic((out / "profiles.csv").string(), diagenesis_profiles_csv(whole, m.profiles));
  files.push_back("profiles.csv");
  if (o.write_s2) summary["s2_skipped"] = "a tiled run (the padded FFT needs the whole image)";
  summary["tiles"] = {{"count", tiles},
                      {"tile_dims", {plan.tile_dims[0], plan.tile_dims[1], plan.tile_dims[2]}},
                      {"max_memory_bytes", o.max_memory_bytes},
                      {"peak_memory_bytes", process_peak_rss_bytes()},
                      {"not_written", "labels.tif and labels.vdb (a tiled run writes the labels as NRRD)"}};
  summary["files"] = files;
  summary["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_summary(o.out, summary);
  std::cerr << "diagenesis (tiles): porosity " << m.porosity_before << " -> " << m.porosity_after;
  if (o.cement_enabled) std::cerr << " (kappa " << cement.kappa << ")";
  std::cerr << ", peak memory " << process_peak_rss_bytes() / (1024.0 * 1024 * 1024) << " GiB, outputs in " << o.out << "\n";
  return summary;
}

}  // namespace sedrock::app
