// The transport stage's options: `[flow]` config keys and sedrock-flow's command line.
#include "sedrock/stages/flow_options.hpp"


#include <cmath>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw dem::InputError("'" + field + "' " + why);
}
void finite_positive(double v, const std::string& field, const std::string& unit) {
  if (!std::isfinite(v) || !(v > 0)) fail(field, "must be finite and positive (" + unit + ")");
}
}  // namespace

std::vector<int> parse_axes(const std::string& text, const std::string& field) {
  if (text == "all") return {0, 1, 2};
  if (text == "x") return {0};
  if (text == "y") return {1};
  if (text == "z") return {2};
  fail(field, "must be x, y, z or all, got '" + text + "'");
}

void read_flow_config(Config& cfg, bool with_paths, FlowOptions& o) {
  const std::string p = "flow.";
  if (with_paths) {
    o.image = cfg.string(p + "image", o.image);
    o.pack = cfg.string(p + "pack", o.pack);
    o.out = cfg.string(p + "out", o.out);
    if (cfg.has(p + "voxel_m")) o.voxel_m = cfg.number(p + "voxel_m", 0);
  }
  // In the chain, the sub-volume of the final image to solve (default the whole image).
  if (cfg.has(p + "region_m")) {
    const auto r = cfg.numbers(p + "region_m", {});
    if (r.size() != 6) fail(p + "region_m", "needs six numbers x0,x1,y0,y1,z0,z1 (metres)");
    o.region_m = std::array<double, 6>{r[0], r[1], r[2], r[3], r[4], r[5]};
  }
  if (cfg.has(p + "axis")) o.axes = parse_axes(cfg.string(p + "axis", "all"), p + "axis");
  o.periodic = cfg.boolean(p + "periodic", o.periodic);
  const long refine = cfg.integer(p + "refine", o.refine);
  if (refine < 1 || refine > 8) fail(p + "refine", "must be a whole number in 1..8");
  o.refine = int(refine);
  const long layers = cfg.integer(p + "reservoir_layers", o.reservoir_layers);
  if (layers < 1 || layers > 64) fail(p + "reservoir_layers", "must be a whole number in 1..64");
  o.reservoir_layers = int(layers);
  // flow.tau: "auto" (the default: chosen for each axis from the geometry) or τ+ itself.
  if (cfg.is_string(p + "tau")) {
    const std::string t = cfg.string(p + "tau", "auto");
    if (t != "auto") fail(p + "tau", "must be \"auto\" or a number in (0.5, 100], got '" + t + "'");
    o.stokes.tau.reset();
  } else if (cfg.has(p + "tau")) {
    o.stokes.tau = cfg.number(p + "tau", 0);
  }
  o.stokes.magic = cfg.number(p + "magic", o.stokes.magic);
  o.stokes.seal_edges = cfg.boolean(p + "seal_edges", o.stokes.seal_edges);
  o.stokes.tolerance = cfg.number(p + "tolerance", o.stokes.tolerance);
  const long check = cfg.integer(p + "check_every", o.stokes.check_every);
  if (check < 1 || check > 1'000'000) fail(p + "check_every", "must be a whole number of steps in 1..1000000");
  o.stokes.check_every = check;
  const long steps = cfg.integer(p + "max_steps", o.stokes.max_steps);
  if (steps < 1 || steps > 1'000'000'000) fail(p + "max_steps", "must be a whole number of steps in 1..1e9");
  o.stokes.max_steps = steps;
  o.conduction_enabled = cfg.boolean(p + "conduction", o.conduction_enabled);
  o.conduction.tolerance = cfg.number(p + "conduction_tolerance", o.conduction.tolerance);
  const long its = cfg.integer(p + "conduction_max_iterations", o.conduction.max_iterations);
  if (its < 1 || its > 1'000'000'000) fail(p + "conduction_max_iterations", "must be a whole number in 1..1e9");
  o.conduction.max_iterations = its;
  o.viscosity_pa_s = cfg.number(p + "viscosity_pa_s", o.viscosity_pa_s);
  o.density_kg_m3 = cfg.number(p + "density_kg_m3", o.density_kg_m3);
  o.pressure_gradient_pa_per_m = cfg.number(p + "pressure_gradient_pa_per_m", o.pressure_gradient_pa_per_m);
  o.max_memory_bytes = cfg.number(p + "max_memory_bytes", o.max_memory_bytes);
  if (cfg.has(p + "threads")) {
    const long t = cfg.integer(p + "threads", 0);
    check_threads(t, p + "threads");
    o.threads = int(t);
  }
  o.write_velocity = cfg.boolean(p + "outputs.velocity", o.write_velocity);
  o.write_png = cfg.boolean(p + "outputs.png", o.write_png);
  o.config_source = cfg.source();
}

void check_flow_options(const FlowOptions& o) {
  if (o.image.empty() == o.pack.empty())
    fail(o.image.empty() ? "image" : "pack", "exactly one of --image (a label TIFF) and --pack (a pack CSV) is needed");
  if (!o.pack.empty() && !o.voxel_m) fail("voxel", "is required with --pack (the voxel edge in metres)");
  if (o.voxel_m) finite_positive(*o.voxel_m, "voxel", "metres");
  if (o.region_m)
    for (double v : *o.region_m)
      if (!std::isfinite(v)) fail("region", "must hold six finite numbers (metres)");
  if (o.axes.empty()) fail("axis", "needs at least one axis");
  if (o.stokes.tau && !(*o.stokes.tau > 0.5 && *o.stokes.tau <= 100))
    fail("flow.tau", "must be \"auto\" or a number in (0.5, 100]");
  finite_positive(o.stokes.magic, "flow.magic", "dimensionless");
  finite_positive(o.stokes.tolerance, "flow.tolerance", "relative change of k per check");
  if (o.stokes.tolerance >= 1) fail("flow.tolerance", "must be below 1");
  finite_positive(o.conduction.tolerance, "flow.conduction_tolerance", "relative residual");
  if (o.conduction.tolerance >= 1) fail("flow.conduction_tolerance", "must be below 1");
  finite_positive(o.viscosity_pa_s, "flow.viscosity_pa_s", "Pa s");
  finite_positive(o.density_kg_m3, "flow.density_kg_m3", "kg/m^3");
  finite_positive(o.pressure_gradient_pa_per_m, "flow.pressure_gradient_pa_per_m", "Pa/m");
  if (!std::isfinite(o.max_memory_bytes) || o.max_memory_bytes < 0)
    fail("flow.max_memory_bytes", "must be finite and >= 0 (bytes; 0: the machine's available memory)");
  if (o.out.empty()) fail("out", "must not be empty");
}


}  // namespace sedrock::app
