// The diagenesis stage's options: config keys and sedrock-diagenesis's command line.
#include "sedrock/stages/diagenesis_options.hpp"


#include <cmath>
#include <iostream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw dem::InputError("'" + field + "' " + why);
}

}  // namespace

voxel::FlakeOrientation flake_orientation_of(const std::string& s, const std::string& field) {
  if (s == "normal") return voxel::FlakeOrientation::normal;
  if (s == "parallel") return voxel::FlakeOrientation::parallel;
  fail(field, "must be \"normal\" or \"parallel\", got \"" + s + "\"");
}

std::int64_t parse_memory_bytes(const std::string& text, const std::string& field) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    fail(field, "must be a size such as 8G, 512M or a number of bytes, got \"" + text + "\"");
  }
  double unit = 1;
  const std::string suffix = text.substr(used);
  if (suffix == "K" || suffix == "KiB") unit = 1024.0;
  else if (suffix == "M" || suffix == "MiB") unit = 1024.0 * 1024;
  else if (suffix == "G" || suffix == "GiB") unit = 1024.0 * 1024 * 1024;
  else if (suffix == "T" || suffix == "TiB") unit = 1024.0 * 1024 * 1024 * 1024;
  else if (!suffix.empty()) fail(field, "has an unknown unit '" + suffix + "' (K, M, G or T: binary, 8G = 8 GiB)");
  const double bytes = v * unit;
  if (!std::isfinite(bytes) || !(bytes >= 1) || bytes > 9.0e18) fail(field, "must be a positive size, got \"" + text + "\"");
  return static_cast<std::int64_t>(bytes);
}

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
  o.write_nrrd = cfg.boolean(p + "outputs.nrrd", o.write_nrrd);
  if (cfg.has(p + "max_memory")) o.max_memory_bytes = parse_memory_bytes(cfg.string(p + "max_memory", ""), p + "max_memory");
  const std::string c = p + "clay.";
  o.clay.lining_fraction = cfg.number(c + "lining_fraction", o.clay.lining_fraction);
  o.clay.filling_fraction = cfg.number(c + "filling_fraction", o.clay.filling_fraction);
  o.clay.flake_length_m = cfg.number(c + "flake_length_m", o.clay.flake_length_m);
  o.clay.flake_width_m = cfg.number(c + "flake_width_m", o.clay.flake_width_m);
  o.clay.flake_thickness_m = cfg.number(c + "flake_thickness_m", o.clay.flake_thickness_m);
  if (cfg.has(c + "orientation")) o.clay.lining_orientation = flake_orientation_of(cfg.string(c + "orientation", ""), c + "orientation");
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


}  // namespace sedrock::app
