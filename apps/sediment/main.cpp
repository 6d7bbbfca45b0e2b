// sedrock-sediment: gravity sedimentation (Sec. III.A). Generate grains from a size distribution,
// place them at random, settle under gravity until F_u/F_c < criterion; write pack.csv, VTK
// snapshots and summary.json (porosity in the paper's region and in the golden layer).
//
//   sedrock-sediment [--config FILE] [--out DIR] [--seed N] [--grains N] [--threads N]
//                    [--resume CHECKPOINT] [--checkpoint-every STEPS] [--checkpoint-every-wall-s S]
//                    [--force]
// Defaults are the paper's Fig. 4 case; every config key: docs/config-reference.md.
#include <CLI/CLI.hpp>

#include "run_app.hpp"
#include "cli_options.hpp"
#include "sedrock/stages/config.hpp"
#include "sedrock/stages/stage_sediment.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {

int body(int argc, char** argv) {
  CLI::App cli{"sedrock-sediment: gravity sedimentation of a grain pack"};
  std::string config_path, out = "out/sediment", resume;
  app::SedimentOverrides o;
  cli.add_option("--config", config_path, "TOML config file (keys: docs/config-reference.md)")->check(CLI::ExistingFile);
  cli.add_option("--out", out, "output folder");
  cli.add_option("--seed", o.seed, "random seed (overrides 'seed')")->check(CLI::NonNegativeNumber);
  cli.add_option("--grains", o.grains, "number of grains; the footprint scales, the pack height stays")
      ->check(CLI::Range(2L, 100'000'000L));
  cli.add_option("--threads", o.threads, "threads, 1..256 (overrides 'solver.threads')")->check(CLI::Range(1, app::kMaxThreads));
  cli.add_option("--resume", resume, "continue from a checkpoint written by an earlier run")->check(CLI::ExistingFile);
  app::add_checkpoint_options(cli, o.checkpoint_every, o.checkpoint_every_wall_s);
  cli.add_flag("--force", o.force, "run with a time step above sqrt(m_min/Kn)");
  cli.add_flag("--periodic-sides", o.periodic_sides, "periodic x and y (no side walls; sets 'pack.periodic_sides')");
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  app::Config cfg = config_path.empty() ? app::Config{} : app::Config::load(config_path);
  const app::SedimentPlan plan = app::read_sediment_plan(cfg, o);
  cfg.reject_unknown();
  app::run_sediment(plan, out, resume);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-sediment", argc, argv, body); }
