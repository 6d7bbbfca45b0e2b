// The diagenesis stage's options: config keys and sedrock-diagenesis's command line.
#include "cli_options.hpp"
#include "diagenesis_options.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw dem::InputError("'" + field + "' " + why);
}

voxel::FlakeOrientation orientation_of(const std::string& s, const std::string& field) {
  if (s == "normal") return voxel::FlakeOrientation::normal;
  if (s == "parallel") return voxel::FlakeOrientation::parallel;
  fail(field, "must be \"normal\" or \"parallel\", got \"" + s + "\"");
}
}  // namespace

void read_diagenesis_config(Config& cfg, const std::string& p, bool with_paths, DiagenesisOptions& o) {
  // Keys that lost their unit-free names: a clear message instead of "unknown key".
  for (const auto& [old_key, new_key] :
       {std::pair<const char*, const char*>{"voxel", "voxel_m"}, {"region", "region_m"},
        {"clay.flake_length", "clay.flake_length_m"}, {"clay.flake_width", "clay.flake_width_m"},
        {"clay.flake_thickness", "clay.flake_thickness_m"}, {"clay.aggregate_radius", "clay.aggregate_radius_m"},
        {"clay.contact_exclusion", "clay.contact_exclusion_m"}})
    // (In a chain, `diagenesis.region` is the chain's own rule: layer, paper_region or pack.)
    if (cfg.has(p + old_key) && (with_paths || std::string(old_key) != "region"))
      throw dem::InputError(cfg.source() + ": config key '" + p + old_key + "' is now '" + p + new_key +
                            "' (metres)");
  if (with_paths) {
    o.pack = cfg.string(p + "pack", o.pack);
    o.out = cfg.string(p + "out", o.out);
  }
  if (cfg.has(p + "region_m")) {
    const auto r = cfg.numbers(p + "region_m", {});
    if (r.size() != 6) fail(p + "region_m", "needs six numbers x0,x1,y0,y1,z0,z1 (metres)");
    o.region_m = std::array<double, 6>{r[0], r[1], r[2], r[3], r[4], r[5]};
  }
  o.voxel_m = cfg.number(p + "voxel_m", o.voxel_m);
  o.cement.xi = cfg.number(p + "xi", o.cement.xi);
  o.cement.zeta = cfg.number(p + "zeta", o.cement.zeta);
  if (cfg.has(p + "kappa") && cfg.has(p + "target_porosity"))
    fail(p + "kappa", "and '" + p + "target_porosity' exclude each other (κ is solved for the target)");
  o.cement.kappa = cfg.number(p + "kappa", o.cement.kappa);
  if (cfg.has(p + "target_porosity")) o.target_porosity = cfg.number(p + "target_porosity", 0);
  o.cement_enabled = cfg.boolean(p + "cement", o.cement_enabled);
  const long seed = cfg.integer(p + "seed", long(o.seed));
  if (seed < 0) fail(p + "seed", "must be a non-negative integer");
  o.seed = std::uint64_t(seed);
  if (cfg.has(p + "threads")) {
    const long t = cfg.integer(p + "threads", 0);
    check_threads(t, p + "threads");
    o.threads = int(t);
  }
  o.write_tiff = cfg.boolean(p + "outputs.tiff", o.write_tiff);
  o.write_vdb = cfg.boolean(p + "outputs.vdb", o.write_vdb);
  o.write_png = cfg.boolean(p + "outputs.png", o.write_png);
  o.write_s2 = cfg.boolean(p + "outputs.s2", o.write_s2);
  const std::string c = p + "clay.";
  o.clay.lining_fraction = cfg.number(c + "lining_fraction", o.clay.lining_fraction);
  o.clay.filling_fraction = cfg.number(c + "filling_fraction", o.clay.filling_fraction);
  o.clay.flake_length_m = cfg.number(c + "flake_length_m", o.clay.flake_length_m);
  o.clay.flake_width_m = cfg.number(c + "flake_width_m", o.clay.flake_width_m);
  o.clay.flake_thickness_m = cfg.number(c + "flake_thickness_m", o.clay.flake_thickness_m);
  if (cfg.has(c + "orientation")) o.clay.lining_orientation = orientation_of(cfg.string(c + "orientation", ""), c + "orientation");
  const long per = cfg.integer(c + "flakes_per_aggregate", o.clay.flakes_per_aggregate);
  if (per < 1 || per > voxel::kMaxFlakesPerAggregate)
    fail(c + "flakes_per_aggregate", "must be a whole number in 1.." + std::to_string(voxel::kMaxFlakesPerAggregate));
  o.clay.flakes_per_aggregate = int(per);
  o.clay.aggregate_radius_m = cfg.number(c + "aggregate_radius_m", o.clay.aggregate_radius_m);
  o.clay.contact_exclusion_m = cfg.number(c + "contact_exclusion_m", o.clay.contact_exclusion_m);
  o.config_source = cfg.source();
}

void check_diagenesis_options(const DiagenesisOptions& o) {
  if (o.pack.empty()) fail("pack", "is required (--pack FILE or 'pack' in the config)");
  if (!(o.voxel_m > 0) || !std::isfinite(o.voxel_m)) fail("voxel_m", "must be finite and positive (metres)");
  if (!std::isfinite(o.cement.xi)) fail("xi", "must be finite");
  if (!std::isfinite(o.cement.zeta)) fail("zeta", "must be finite");
  if (!std::isfinite(o.cement.kappa) || o.cement.kappa < 0) fail("kappa", "must be finite and >= 0");
  if (o.target_porosity && !(*o.target_porosity >= 0 && *o.target_porosity <= 1))
    fail("target_porosity", "must be a fraction in [0, 1]");
  if (o.target_porosity && !o.cement_enabled) fail("target_porosity", "needs cementation (remove --no-cement)");
  if (o.region_m)
    for (double v : *o.region_m)
      if (!std::isfinite(v)) fail("region_m", "must hold six finite numbers (metres)");
  if (o.out.empty()) fail("out", "must not be empty");
  try {
    voxel::validate_clay_params(o.clay);
  } catch (const std::exception& e) {
    fail("clay", std::string("parameters: ") + e.what());
  }
}

DiagenesisCommandLine parse_diagenesis_command_line(int argc, char** argv) {
  CLI::App app{"sedrock-diagenesis: voxelize a compacted pack, grow Eq. 16 quartz cement in power cells, "
               "add clay, measure the pore space and write images (Jin, Patzek & Silin 2004, Sec. III.C)."};
  std::string config, pack, region, out, orientation;
  double voxel_m = 0, xi = 0, zeta = 0, kappa = 0, target = 0, lining = 0, filling = 0, flake_len = 0, flake_wid = 0,
         flake_thk = 0, aggregate_radius = 0, exclusion = 0;
  std::uint64_t seed = 0;
  int threads = 0, per_aggregate = 0;
  bool no_cement = false;
  app.add_option("--config", config, "TOML config file (unknown keys are errors); options below override it")
      ->check(CLI::ExistingFile);
  app.add_option("--pack", pack, "pack CSV (id,x,y,z,r in metres; '# box' line)");
  app.add_option("--region", region, "x0,x1,y0,y1,z0,z1 in metres (default: the pack box)");
  app.add_option("--voxel", voxel_m, "voxel size h in metres (default 5e-6)");
  app.add_option("--xi", xi, "Eq. 16 grain-size exponent xi (default 1)");
  app.add_option("--zeta", zeta, "Eq. 16 growth exponent zeta (default 1)");
  auto* k = app.add_option("--kappa", kappa, "Eq. 16 coefficient kappa in mm^(1-zeta) (default 0.435)");
  auto* t = app.add_option("--target-porosity", target, "final porosity in [0,1]: solve kappa for it");
  k->excludes(t);
  app.add_flag("--no-cement", no_cement, "skip cementation");
  app.add_option("--seed", seed, "random seed (clay)");
  app.add_option("--out", out, "output folder");
  app.add_option("--threads", threads, "worker threads, 1..256 (not given: all cores)")->check(CLI::Range(1, kMaxThreads));
  app.add_option("--clay-lining", lining, "pore-lining clay, fraction of bulk volume");
  app.add_option("--clay-filling", filling, "pore-filling clay, fraction of bulk volume");
  app.add_option("--clay-flake-length", flake_len, "flake length (m)");
  app.add_option("--clay-flake-width", flake_wid, "flake width (m)");
  app.add_option("--clay-flake-thickness", flake_thk, "flake thickness (m)");
  app.add_option("--clay-orientation", orientation, "lining flakes normal|parallel to the grain surface")
      ->check(CLI::IsMember({"normal", "parallel"}));
  app.add_option("--clay-flakes-per-aggregate", per_aggregate, "filling: flakes per aggregate (1 = single flakes)")
      ->check(CLI::Range(1, voxel::kMaxFlakesPerAggregate));
  app.add_option("--clay-aggregate-radius", aggregate_radius, "filling: aggregate radius (m)");
  app.add_option("--clay-contact-exclusion", exclusion, "no lining this close to a grain contact (m)");
  DiagenesisCommandLine r;
  if (const auto rc = parse_command_line(app, argc, argv)) {
    r.exit_code = *rc;
    return r;
  }
  DiagenesisOptions o;
  if (!config.empty()) {
    Config cfg = Config::load(config);
    read_diagenesis_config(cfg, "", true, o);
    cfg.reject_unknown();
  }
  auto given = [&](const char* flag) { return app.count(flag) > 0; };
  if (given("--pack")) o.pack = pack;
  if (given("--region")) o.region_m = parse_region(region, "--region");
  if (given("--voxel")) o.voxel_m = voxel_m;
  if (given("--xi")) o.cement.xi = xi;
  if (given("--zeta")) o.cement.zeta = zeta;
  if (given("--kappa")) {
    o.cement.kappa = kappa;
    o.target_porosity.reset();
  }
  if (given("--target-porosity")) o.target_porosity = target;
  if (no_cement) o.cement_enabled = false;
  if (given("--seed")) o.seed = seed;
  if (given("--out")) {
    if (out.empty()) fail("--out", "must not be empty");
    o.out = out;
  }
  if (given("--threads")) o.threads = threads;
  if (given("--clay-lining")) o.clay.lining_fraction = lining;
  if (given("--clay-filling")) o.clay.filling_fraction = filling;
  if (given("--clay-flake-length")) o.clay.flake_length_m = flake_len;
  if (given("--clay-flake-width")) o.clay.flake_width_m = flake_wid;
  if (given("--clay-flake-thickness")) o.clay.flake_thickness_m = flake_thk;
  if (given("--clay-orientation")) o.clay.lining_orientation = orientation_of(orientation, "--clay-orientation");
  if (given("--clay-flakes-per-aggregate")) o.clay.flakes_per_aggregate = per_aggregate;
  if (given("--clay-aggregate-radius")) o.clay.aggregate_radius_m = aggregate_radius;
  if (given("--clay-contact-exclusion")) o.clay.contact_exclusion_m = exclusion;
  // The command line's numbers name their flag when they are not finite.
  for (const auto& [flag, v] : {std::pair<const char*, double>{"--xi", o.cement.xi}, {"--zeta", o.cement.zeta},
                                {"--voxel", o.voxel_m}, {"--kappa", o.cement.kappa}})
    if (given(flag) && !std::isfinite(v)) fail(flag, "must be finite");
  o.clay.seed = o.seed;
  check_diagenesis_options(o);
  r.options = o;
  return r;
}

}  // namespace sedrock::app
