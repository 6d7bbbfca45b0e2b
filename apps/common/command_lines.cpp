// The apps' command lines (command_lines.hpp).
#include "command_lines.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <set>

#include "cli_options.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/stages/resources.hpp"
#include "sedrock/stages/value_checks.hpp"

namespace sedrock::app {

namespace {
[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw dem::InputError("'" + field + "' " + why);
}
}  // namespace

DiagenesisCommandLine parse_diagenesis_command_line(int argc, char** argv) {
  CLI::App app{"sedrock-diagenesis: voxelize a compacted pack, grow Eq. 16 quartz cement in power cells, "
               "add clay, measure the pore space and write images (Jin, Patzek & Silin 2004, Sec. III.C)."};
  std::string config, pack, region, out, orientation;
  double voxel_m = 0, xi = 0, zeta = 0, kappa = 0, target = 0, lining = 0, filling = 0, flake_len = 0, flake_wid = 0,
         flake_thk = 0, aggregate_radius = 0, exclusion = 0;
  std::uint64_t seed = 0;
  int threads = 0, per_aggregate = 0;
  bool no_cement = false, nrrd = false;
  std::string max_memory;
  add_config_option(app, config);
  app.add_option("--pack", pack, "pack CSV (id,x,y,z,r in metres; '# box' line)");
  app.add_option("--region", region, "x0,x1,y0,y1,z0,z1 in metres (default: the pack box)");
  app.add_option("--voxel", voxel_m, "voxel size h in metres (default 5e-6)");
  app.add_option("--xi", xi, "Eq. 16 grain-size exponent xi (default 1)");
  app.add_option("--zeta", zeta, "Eq. 16 growth exponent zeta (default 1)");
  auto* k = app.add_option("--kappa", kappa, "Eq. 16 coefficient kappa in mm^(1-zeta) (default 0.435)");
  auto* t = app.add_option("--target-porosity", target, "final porosity in [0,1]: solve kappa for it");
  k->excludes(t);
  app.add_flag("--no-cement", no_cement, "skip cementation");
  app.add_option("--max-memory", max_memory,
                 "bound on memory, e.g. 8G: a larger image is computed tile by tile (docs/voxel.md)");
  app.add_flag("--nrrd", nrrd, "also write labels.nhdr + labels.raw (NRRD; always in a tiled run)");
  add_seed_option(app, seed, "the clay flakes");
  add_out_option(app, out, false);
  add_threads_option(app, threads, "every core");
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
  if (nrrd) o.write_nrrd = true;
  if (given("--max-memory")) o.max_memory_bytes = parse_memory_bytes(max_memory, "--max-memory");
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
  if (given("--clay-orientation")) o.clay.lining_orientation = flake_orientation_of(orientation, "--clay-orientation");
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

FlowCommandLine parse_flow_command_line(int argc, char** argv) {
  CLI::App app{"sedrock-flow: the permeability (steady Stokes flow, TRT lattice Boltzmann) and the formation "
               "factor (conduction through the pore fluid) of a label image or a pack, along x, y and z."};
  std::string config, image, pack, out, axis, openfoam;
  std::vector<double> region;
  double voxel_m = 0;
  int threads = 0, refine = 0;
  bool periodic = false;
  add_config_option(app, config);
  app.add_option("--image", image, "label TIFF (0 pore, 1 grain, 2 cement, 3 clay; voxel size from its scale)");
  app.add_option("--pack", pack, "pack CSV (id,x,y,z,r in metres), rasterized at --voxel");
  app.add_option("--voxel", voxel_m, "voxel edge in metres (required with --pack; overrides the TIFF's)");
  app.add_option("--region", region, "x0 x1 y0 y1 z0 z1 in metres (default: the whole image or pack box)")
      ->expected(6)->delimiter(',');
  app.add_option("--axis", axis, "x, y, z or all (default all)")->check(CLI::IsMember({"x", "y", "z", "all"}));
  app.add_option("--refine", refine, "split every voxel into N^3 voxels before solving (1..8; default 1)")
      ->check(CLI::Range(1, 8));
  app.add_flag("--periodic", periodic, "treat the box as a periodic cell on every axis (no reservoirs)");
  add_threads_option(app, threads, "every core");
  add_out_option(app, out, false);
  app.add_option("--export-openfoam", openfoam, "also write an OpenFOAM case of the same voxels into this folder");
  FlowCommandLine r;
  if (const auto rc = parse_command_line(app, argc, argv)) {
    r.exit_code = *rc;
    return r;
  }
  FlowOptions o;
  if (!config.empty()) {
    Config cfg = Config::load(config);
    read_flow_config(cfg, true, o);
    cfg.reject_unknown();
  }
  auto given = [&](const char* flag) { return app.count(flag) > 0; };
  if (given("--image")) o.image = image;
  if (given("--pack")) o.pack = pack;
  if (given("--voxel")) {
    if (!std::isfinite(voxel_m) || !(voxel_m > 0)) fail("--voxel", "must be finite and positive (metres)");
    o.voxel_m = voxel_m;
  }
  if (given("--region")) {
    if (region.size() != 6) fail("--region", "needs six numbers x0 x1 y0 y1 z0 z1 (metres)");
    for (double v : region)
      if (!std::isfinite(v)) fail("--region", "must hold six finite numbers (metres)");
    o.region_m = std::array<double, 6>{region[0], region[1], region[2], region[3], region[4], region[5]};
  }
  if (given("--axis")) o.axes = parse_axes(axis, "--axis");
  if (periodic) o.periodic = true;
  if (given("--refine")) o.refine = refine;
  if (given("--threads")) o.threads = threads;
  if (given("--out")) {
    if (out.empty()) fail("--out", "must not be empty");
    o.out = out;
  }
  if (given("--export-openfoam")) {
    if (openfoam.empty()) fail("--export-openfoam", "must name a folder");
    o.export_openfoam = openfoam;
  }
  check_flow_options(o);
  r.options = o;
  return r;
}

bool read_run_spec(int argc, char** argv, RunSpec& spec, int& exit_code) {
  CLI::App cli{"sedrock-biaxial: bonded-grain compression test at constant lateral stress (paper Sec. IV)"};
  BiaxialFlags f;
  add_config_option(cli, spec.config_path, "the paper's case (configs/paper/fig13-17-biaxial.toml)");
  add_out_option(cli, spec.out, true);
  add_seed_option(cli, f.seed, "the grains, their placement and the bond strengths");
  add_threads_option(cli, f.threads, "'solver.threads', else 1");
  cli.add_option("--scale", f.scale, "specimen width and height x S, grains x S^d (same grain sizes)")
      ->check(CLI::Range(0.05, 4.0));
  cli.add_option("--rate", f.rate, "axial strain rate (1/s)")->check(CLI::PositiveNumber);
  cli.add_option("--confining-stress", f.p3, "confining stress P3 (Pa)")->check(CLI::PositiveNumber);
  cli.add_option("--max-strain", f.max_strain, "stop loading at this axial strain (fraction)")->check(CLI::Range(1e-6, 0.5));
  cli.add_option("--damping", f.damping, "local (PFC local damping 0.5, default) or viscous (drag alpha = alpha_bar/T*)")
      ->check(CLI::IsMember({"local", "viscous"}));
  cli.add_option("--dim", f.dim, "2: disks, biaxial (default); 3: spheres, triaxial")->check(CLI::IsMember({2, 3}));
  cli.add_flag("--no-break", spec.no_break, "bonds never break (the elastic check)");
  cli.add_option("--specimen", spec.specimen_path, "run on this pack (pack.csv, its '# box' gives the walls)")
      ->check(CLI::ExistingFile);
  cli.add_option("--genesis", spec.genesis_path,
                 "test the bonded specimen an earlier run saved (its genesis.bin), e.g. at another rate or P3")
      ->check(CLI::ExistingFile);
  ResumeRequest resume;
  add_resume_option(cli, resume, ResumeForm::OwnFolder);
  add_checkpoint_options(cli, f.checkpoint_every, f.checkpoint_wall);
  add_force_option(cli, spec.force);
  if (const auto rc = parse_command_line(cli, argc, argv)) {
    exit_code = *rc;
    return false;
  }
  spec.resume = resume.given;
  for (const CLI::Option* opt : cli.get_options())
    if (opt->count() > 0) f.given.insert(opt->get_name());
  if (spec.out.empty()) throw dem::InputError("'--out' must not be empty");
  if (int(!spec.genesis_path.empty()) + int(!spec.specimen_path.empty()) + int(spec.resume) > 1)
    throw dem::InputError("'--genesis', '--specimen' and '--resume' exclude each other");
  Config c = spec.config_path.empty() ? Config{} : Config::load(spec.config_path);
  read_run_spec_config(c, f, spec);
  return true;
}

}  // namespace sedrock::app
