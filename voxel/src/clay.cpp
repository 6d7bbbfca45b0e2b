// Clay on a whole grid (apply_clay) and the cut of each kind's earliest voxels (choose_clay_cut);
// the flakes themselves are in clay_flakes.cpp.
#include <cmath>
#include <string>

#include "sedrock/voxel/clay.hpp"
#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

void validate_clay_params(const ClayParams& p) {
  auto fraction = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0 || v > 1) throw InputError(std::string("clay ") + name + " must be a fraction in [0, 1]");
  };
  auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0) throw InputError(std::string("clay ") + name + " must be finite and positive");
  };
  fraction(p.lining_fraction, "lining_fraction");
  fraction(p.filling_fraction, "filling_fraction");
  positive(p.flake_length_m, "flake_length_m");
  positive(p.flake_width_m, "flake_width_m");
  positive(p.flake_thickness_m, "flake_thickness_m");
  positive(p.aggregate_radius_m, "aggregate_radius_m");
  if (p.flakes_per_aggregate < 1 || p.flakes_per_aggregate > kMaxFlakesPerAggregate)
    throw InputError("clay flakes_per_aggregate must lie in 1.." + std::to_string(kMaxFlakesPerAggregate) + ", got " +
                     std::to_string(p.flakes_per_aggregate));
  if (!std::isfinite(p.contact_exclusion_m)) throw InputError("clay contact_exclusion_m must be finite");
}

ClayCut choose_clay_cut(const char* kind, std::int64_t target, std::int64_t room, double bulk_voxels, double t_start,
                        const ClayPass& pass) {
  ClayCut cut;  // takes nothing
  if (target <= 0) return cut;
  if (!(t_start > 0) || !std::isfinite(t_start)) t_start = 1.0;
  double t_max = t_start;
  std::int64_t last = -1;
  for (;;) {
    KthSmallest kth;
    const auto offer = [&](double t, std::int64_t i) { kth.offer(t, i); };
    const std::int64_t room_left = pass(t_max, offer);
    if (room > room_left) {
      throw InputError("clay: lining_fraction + filling_fraction exceeds the pore fraction left (" +
                       std::to_string(static_cast<double>(room_left) / bulk_voxels) + ")");
    }
    if (kth.count() >= target) {
      kth.choose(target);
      pass(t_max, offer);
      cut.time = kth.result();
      cut.index = kth.result_tie();
      return cut;
    }
    // The amount cannot be placed when twice the flakes add under 1% more clay to at least 1,000
    // voxels and ten more such gains would still fall short (the sites are taken: coverage
    // saturates), or when the time has grown 2^10-fold. (A few voxels with no new arrival by
    // chance are not a stall.)
    const double now = static_cast<double>(kth.count());
    const double gain = now - static_cast<double>(last);
    const bool stalled = last >= 1000 && gain < 0.01 * static_cast<double>(last) && now + 10 * gain < static_cast<double>(target);
    if (stalled || t_max > 1024 * t_start) {
      throw InputError(std::string("clay: could not place the pore ") + kind + ": only " + std::to_string(kth.count()) +
                       " of its " + std::to_string(target) + " voxels are within reach of its flakes" +
                       (std::string(kind) == "lining" ? " (no free grain surface left: lower lining_fraction or the flake size)"
                                                      : " (lower filling_fraction)"));
    }
    last = kth.count();
    t_max *= 2;
  }
}

ClayStats apply_clay(LabelGrid& grid, const std::vector<Sphere>& spheres, const ClayParams& p) {
  const VoxelLattice& lat = grid.lattice();
  const ClayModel model(lat, spheres, p);
  ClayStats stats;
  if (model.lining_target() + model.filling_target() == 0) return stats;
  const double bulk = static_cast<double>(lat.count());
  const std::int64_t pores = grid.label_counts()[0];
  if (model.lining_target() + model.filling_target() > pores) {
    throw InputError("clay: lining_fraction + filling_fraction exceeds the pore fraction left (" +
                     std::to_string(static_cast<double>(pores) / bulk) + ")");
  }
  LabelVolume vol = grid.to_volume();
  const IndexBox all = index_box(lat);
  std::vector<double> times;
  // The whole image is one window: each pass computes every voxel's time.
  const ClayCut lining = choose_clay_cut(
      "lining", model.lining_target(), model.lining_target() + model.filling_target(), bulk, model.lining_start_time(),
      [&](double t_max, const std::function<void(double, std::int64_t)>& offer) {
        model.lining_times(vol, all, t_max, all, times);
        return model.offer_times(vol, all, times, all, offer);
      });
  if (model.lining_target() > 0) {
    stats.flakes += model.lining_times(vol, all, lining.time, all, times);
    stats.lining_voxels = model.mark(vol, all, times, lining, all);
  }
  const ClayCut filling = choose_clay_cut(
      "filling", model.filling_target(), model.filling_target(), bulk, model.filling_start_time(),
      [&](double t_max, const std::function<void(double, std::int64_t)>& offer) {
        model.filling_times(vol, all, t_max, all, times);
        return model.offer_times(vol, all, times, all, offer);
      });
  if (model.filling_target() > 0) {
    stats.flakes += model.filling_times(vol, all, filling.time, all, times);
    stats.filling_voxels = model.mark(vol, all, times, filling, all);
  }
  for (std::int64_t k = 0; k < lat.dims[2]; ++k)
    for (std::int64_t j = 0; j < lat.dims[1]; ++j)
      for (std::int64_t i = 0; i < lat.dims[0]; ++i)
        if (vol.at(i, j, k) == static_cast<std::uint8_t>(Label::clay)) grid.set(i, j, k, Label::clay);
  return stats;
}

ClayStats apply_clay_by_tiles(const ClayModel& model, const TilePlan& plan, const ClayWindow& window,
                              const std::function<void(std::int64_t, const LabelVolume&)>& done,
                              const std::function<void(const char*, std::int64_t)>& progress) {
  const VoxelLattice& whole = model.whole();
  const double bulk = static_cast<double>(whole.count());
  std::vector<double> times;
  auto core_of = [&](std::int64_t t) { return index_box(tile_lattice(whole, plan, t)); };
  auto window_of = [&](std::int64_t t, bool last_pass) {
    return window(t, grow_within(core_of(t), model.halo_voxels(), whole), last_pass);
  };
  ClayCut lining, filling;
  // The lining of a window's lining box (its core grown by the filling's reach); counts in the core.
  auto add_lining = [&](LabelVolume& w, const IndexBox& core, ClayStats* stats) {
    if (model.lining_target() == 0) return;
    const IndexBox box = model.lining_box(core);
    const std::int64_t flakes = model.lining_times(w, box, lining.time, core, times);
    const std::int64_t marked = model.mark(w, box, times, lining, core);
    if (stats) {
      stats->flakes += flakes;
      stats->lining_voxels += marked;
    }
  };
  lining = choose_clay_cut("lining", model.lining_target(), model.lining_target() + model.filling_target(), bulk,
                           model.lining_start_time(), [&](double t_max, const std::function<void(double, std::int64_t)>& offer) {
                             std::int64_t room = 0;
                             for (std::int64_t t = 0; t < plan.tiles(); ++t) {
                               const IndexBox core = core_of(t), box = model.lining_box(core);
                               const LabelVolume w = window_of(t, false);
                               model.lining_times(w, box, t_max, core, times);
                               room += model.offer_times(w, box, times, core, offer);
                               progress("clay lining:", t);
                             }
                             return room;
                           });
  filling = choose_clay_cut("filling", model.filling_target(), model.filling_target(), bulk, model.filling_start_time(),
                            [&](double t_max, const std::function<void(double, std::int64_t)>& offer) {
                              std::int64_t room = 0;
                              for (std::int64_t t = 0; t < plan.tiles(); ++t) {
                                const IndexBox core = core_of(t);
                                LabelVolume w = window_of(t, false);
                                add_lining(w, core, nullptr);
                                model.filling_times(w, core, t_max, core, times);
                                room += model.offer_times(w, core, times, core, offer);
                                progress("clay filling:", t);
                              }
                              return room;
                            });
  ClayStats stats;
  for (std::int64_t t = 0; t < plan.tiles(); ++t) {
    const IndexBox core = core_of(t);
    LabelVolume w = window_of(t, true);
    add_lining(w, core, &stats);
    if (model.filling_target() > 0) {
      stats.flakes += model.filling_times(w, core, filling.time, core, times);
      stats.filling_voxels += model.mark(w, core, times, filling, core);
    }
    LabelVolume tile;
    tile.lattice = box_lattice(whole, core);
    tile.labels.resize(static_cast<std::size_t>(core.count()));
    const IndexBox wb = index_box(w.lattice);
    for (std::int64_t k = core.lo[2]; k < core.hi[2]; ++k)
      for (std::int64_t j = core.lo[1]; j < core.hi[1]; ++j)
        for (std::int64_t i = core.lo[0]; i < core.hi[0]; ++i) tile.labels[core.local(i, j, k)] = w.labels[wb.local(i, j, k)];
    w = LabelVolume{};
    done(t, tile);
  }
  return stats;
}

}  // namespace sedrock::voxel
