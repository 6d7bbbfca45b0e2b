// Config file + command line for sedrock-diagenesis.
#include "options.hpp"

#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "config.hpp"

namespace sedrock::diagenesis {

using app::check_threads;

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw std::invalid_argument(field + ": " + why);
}

double parse_number(const std::string& text, const std::string& field) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    fail(field, "'" + text + "' is not a number");
  }
  if (used != text.size()) fail(field, "'" + text + "' is not a number");
  if (!std::isfinite(v)) fail(field, "must be finite (got '" + text + "')");
  return v;
}

std::array<double, 6> parse_region(const std::string& text, const std::string& field) {
  std::array<double, 6> r{};
  std::stringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    if (n >= 6) fail(field, "needs exactly six numbers x0,x1,y0,y1,z0,z1 (metres)");
    r[n++] = parse_number(item, field);
  }
  if (n != 6) fail(field, "needs exactly six numbers x0,x1,y0,y1,z0,z1 (metres)");
  return r;
}

double toml_number(const toml::node& node, const std::string& field) {
  if (auto v = node.value<double>()) {
    if (!std::isfinite(*v)) fail(field, "must be finite");
    return *v;
  }
  fail(field, "must be a number");
}

void apply_config(const std::string& path, Options& o) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw std::invalid_argument(m.str());
  }
  const std::set<std::string> top{"pack", "region", "voxel", "xi", "zeta", "kappa", "target_porosity", "cement",
                                  "seed", "out", "threads", "outputs", "clay"};
  const std::set<std::string> clay_keys{"lining_fraction", "filling_fraction", "flake_length", "flake_width",
                                        "flake_thickness", "orientation", "flakes_per_aggregate",
                                        "aggregate_radius", "contact_exclusion"};
  const std::set<std::string> output_keys{"tiff", "vdb", "png", "s2"};
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    if (!top.count(key)) fail(path, "unknown config key '" + key + "'");
    if (key == "pack") {
      if (!node.is_string()) fail("pack", "must be a string (path)");
      o.pack = *node.value<std::string>();
    } else if (key == "region") {
      const auto* arr = node.as_array();
      if (!arr || arr->size() != 6) fail("region", "must be an array of six numbers (metres)");
      std::array<double, 6> r{};
      for (std::size_t i = 0; i < 6; ++i) r[i] = toml_number(*arr->get(i), "region");
      o.region_m = r;
    } else if (key == "voxel") {
      o.voxel_m = toml_number(node, "voxel");
    } else if (key == "xi") {
      o.cement.xi = toml_number(node, "xi");
    } else if (key == "zeta") {
      o.cement.zeta = toml_number(node, "zeta");
    } else if (key == "kappa") {
      o.cement.kappa = toml_number(node, "kappa");
    } else if (key == "target_porosity") {
      o.target_porosity = toml_number(node, "target_porosity");
    } else if (key == "cement") {
      if (!node.is_boolean()) fail("cement", "must be true or false");
      o.cement_enabled = *node.value<bool>();
    } else if (key == "seed") {
      const auto v = node.value<std::int64_t>();
      if (!v || *v < 0) fail("seed", "must be a non-negative integer");
      o.seed = static_cast<std::uint64_t>(*v);
    } else if (key == "out") {
      if (!node.is_string()) fail("out", "must be a string (folder)");
      o.out = *node.value<std::string>();
    } else if (key == "threads") {
      const auto v = node.value<std::int64_t>();
      if (!v) fail("threads", "must be a whole number");
      check_threads(*v, "threads");
      o.threads = static_cast<int>(*v);
    } else if (key == "outputs") {
      const auto* tab = node.as_table();
      if (!tab) fail("outputs", "must be a table");
      for (const auto& [ok, on] : *tab) {
        const std::string name(ok.str());
        if (!output_keys.count(name)) fail(path, "unknown config key 'outputs." + name + "'");
        if (!on.is_boolean()) fail("outputs." + name, "must be true or false");
        const bool b = *on.value<bool>();
        if (name == "tiff") o.write_tiff = b;
        if (name == "vdb") o.write_vdb = b;
        if (name == "png") o.write_png = b;
        if (name == "s2") o.write_s2 = b;
      }
    } else if (key == "clay") {
      const auto* tab = node.as_table();
      if (!tab) fail("clay", "must be a table");
      for (const auto& [ck, cn] : *tab) {
        const std::string name(ck.str());
        if (!clay_keys.count(name)) fail(path, "unknown config key 'clay." + name + "'");
        const std::string field = "clay." + name;
        if (name == "orientation") {
          const auto s = cn.value<std::string>();
          if (!s || (*s != "normal" && *s != "parallel")) fail(field, "must be \"normal\" or \"parallel\"");
          o.clay.lining_orientation = *s == "normal" ? voxel::FlakeOrientation::normal : voxel::FlakeOrientation::parallel;
        } else if (name == "flakes_per_aggregate") {
          const auto v = cn.value<std::int64_t>();
          if (!v || *v < 1 || *v > voxel::kMaxFlakesPerAggregate)
            fail(field, "must be a whole number in 1.." + std::to_string(voxel::kMaxFlakesPerAggregate));
          o.clay.flakes_per_aggregate = static_cast<int>(*v);
        } else {
          const double v = toml_number(cn, field);
          if (name == "lining_fraction") o.clay.lining_fraction = v;
          if (name == "filling_fraction") o.clay.filling_fraction = v;
          if (name == "flake_length") o.clay.flake_length_m = v;
          if (name == "flake_width") o.clay.flake_width_m = v;
          if (name == "flake_thickness") o.clay.flake_thickness_m = v;
          if (name == "aggregate_radius") o.clay.aggregate_radius_m = v;
          if (name == "contact_exclusion") o.clay.contact_exclusion_m = v;
        }
      }
    }
  }
  o.config_source = path;
}
}  // namespace

std::optional<Options> parse_options(int argc, char** argv) {
  CLI::App app{"sedrock-diagenesis: voxelize a compacted pack, grow Eq. 16 quartz cement in power cells, "
               "add clay, measure the pore space and write images (Jin, Patzek & Silin 2004, Sec. III.C)."};
  std::string config, region, voxel, xi, zeta, kappa, target, seed, out, threads, lining, filling, flake_len,
      flake_wid, flake_thk, orientation, per_aggregate, aggregate_radius, exclusion;
  bool no_cement = false;
  app.add_option("--config", config, "TOML config file (unknown keys are errors); options below override it");
  std::string pack;
  app.add_option("--pack", pack, "pack CSV (id,x,y,z,r in metres; '# box' line)");
  app.add_option("--region", region, "x0,x1,y0,y1,z0,z1 in metres (default: the pack box)");
  app.add_option("--voxel", voxel, "voxel size h in metres (default 5e-6)");
  app.add_option("--xi", xi, "Eq. 16 grain-size exponent xi (default 1)");
  app.add_option("--zeta", zeta, "Eq. 16 growth exponent zeta (default 1)");
  auto* k = app.add_option("--kappa", kappa, "Eq. 16 coefficient kappa in mm^(1-zeta) (default 0.435)");
  auto* t = app.add_option("--target-porosity", target, "final porosity in [0,1]: solve kappa for it");
  k->excludes(t);
  app.add_flag("--no-cement", no_cement, "skip cementation");
  app.add_option("--seed", seed, "random seed (clay)");
  app.add_option("--out", out, "output folder");
  app.add_option("--threads", threads, "worker threads, 1..256 (not given: all cores)");
  app.add_option("--clay-lining", lining, "pore-lining clay, fraction of bulk volume");
  app.add_option("--clay-filling", filling, "pore-filling clay, fraction of bulk volume");
  app.add_option("--clay-flake-length", flake_len, "flake length (m)");
  app.add_option("--clay-flake-width", flake_wid, "flake width (m)");
  app.add_option("--clay-flake-thickness", flake_thk, "flake thickness (m)");
  app.add_option("--clay-orientation", orientation, "lining flakes normal|parallel to the grain surface");
  app.add_option("--clay-flakes-per-aggregate", per_aggregate, "filling: flakes per aggregate (1 = single flakes)");
  app.add_option("--clay-aggregate-radius", aggregate_radius, "filling: aggregate radius (m)");
  app.add_option("--clay-contact-exclusion", exclusion, "no lining this close to a grain contact (m)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(std::string("command line: ") + e.what());
  }
  Options o;
  if (app.count("--config") && (config.empty() || !std::filesystem::is_regular_file(config)))
    fail("--config", "'" + config + "' is not a file");
  if (!config.empty()) apply_config(config, o);
  if (!pack.empty()) o.pack = pack;
  if (!region.empty()) o.region_m = parse_region(region, "--region");
  if (!voxel.empty()) o.voxel_m = parse_number(voxel, "--voxel");
  if (!xi.empty()) o.cement.xi = parse_number(xi, "--xi");
  if (!zeta.empty()) o.cement.zeta = parse_number(zeta, "--zeta");
  if (!kappa.empty()) {
    o.cement.kappa = parse_number(kappa, "--kappa");
    o.target_porosity.reset();
  }
  if (!target.empty()) o.target_porosity = parse_number(target, "--target-porosity");
  if (no_cement) o.cement_enabled = false;
  if (!seed.empty()) {
    const double s = parse_number(seed, "--seed");
    if (s < 0 || s != std::floor(s) || s > 1.8e19) fail("--seed", "must be a non-negative integer");
    o.seed = static_cast<std::uint64_t>(s);
  }
  if (app.count("--out")) {
    if (out.empty()) fail("--out", "must not be empty");
    o.out = out;
  }
  if (!threads.empty()) {
    const double n = parse_number(threads, "--threads");
    if (n != std::floor(n)) fail("--threads", "must be a whole number");
    check_threads(static_cast<long long>(std::max(-1.0, std::min(n, 1e9))), "--threads");
    o.threads = static_cast<int>(n);
  }
  if (!lining.empty()) o.clay.lining_fraction = parse_number(lining, "--clay-lining");
  if (!filling.empty()) o.clay.filling_fraction = parse_number(filling, "--clay-filling");
  if (!flake_len.empty()) o.clay.flake_length_m = parse_number(flake_len, "--clay-flake-length");
  if (!flake_wid.empty()) o.clay.flake_width_m = parse_number(flake_wid, "--clay-flake-width");
  if (!flake_thk.empty()) o.clay.flake_thickness_m = parse_number(flake_thk, "--clay-flake-thickness");
  if (!orientation.empty()) {
    if (orientation != "normal" && orientation != "parallel") fail("--clay-orientation", "must be normal or parallel");
    o.clay.lining_orientation = orientation == "normal" ? voxel::FlakeOrientation::normal : voxel::FlakeOrientation::parallel;
  }
  if (!per_aggregate.empty()) {
    const double n = parse_number(per_aggregate, "--clay-flakes-per-aggregate");
    if (n < 1 || n != std::floor(n) || n > voxel::kMaxFlakesPerAggregate)
      fail("--clay-flakes-per-aggregate", "must be a whole number in 1.." + std::to_string(voxel::kMaxFlakesPerAggregate));
    o.clay.flakes_per_aggregate = static_cast<int>(n);
  }
  if (!aggregate_radius.empty()) o.clay.aggregate_radius_m = parse_number(aggregate_radius, "--clay-aggregate-radius");
  if (!exclusion.empty()) o.clay.contact_exclusion_m = parse_number(exclusion, "--clay-contact-exclusion");
  o.clay.seed = o.seed;
  // Field checks (messages name the field).
  if (o.pack.empty()) fail("pack", "required (--pack FILE or 'pack' in the config)");
  if (!(o.voxel_m > 0)) fail("voxel", "must be positive (metres)");
  if (!std::isfinite(o.cement.xi)) fail("xi", "must be finite");
  if (!std::isfinite(o.cement.zeta)) fail("zeta", "must be finite");
  if (!std::isfinite(o.cement.kappa) || o.cement.kappa < 0) fail("kappa", "must be finite and >= 0");
  if (o.target_porosity && (!std::isfinite(*o.target_porosity) || *o.target_porosity < 0 || *o.target_porosity > 1)) {
    fail("target_porosity", "must be a fraction in [0, 1]");
  }
  try {
    voxel::validate_clay_params(o.clay);
  } catch (const std::exception& e) {
    fail("clay", e.what());
  }
  return o;
}

}  // namespace sedrock::diagenesis
