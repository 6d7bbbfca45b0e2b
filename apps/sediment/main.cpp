// sedrock-sediment: gravity sedimentation (Sec. III.A). Generate grains from a size distribution,
// place them at random, settle under gravity until F_u/F_c < criterion; write pack.csv, VTK
// snapshots and summary.json (porosity in the paper's region and in the golden layer).
//
//   sedrock-sediment [--config FILE] [--out DIR] [--seed N] [--grains N] [--threads N]
//                    [--resume [CHECKPOINT]] [--checkpoint-every STEPS] [--checkpoint-every-wall-s S]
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
  std::string config_path, out = "out/sediment";
  app::ResumeRequest resume;
  app::SedimentOverrides o;
  app::add_config_option(cli, config_path, "the paper's Fig. 4 case");
  app::add_out_option(cli, out, false);
  app::add_seed_option(cli, o.seed, "the grain sizes and their placement");
  cli.add_option("--grains", o.grains, "number of grains; the footprint scales, the pack height stays")
      ->check(CLI::Range(2L, 100'000'000L));
  app::add_threads_option(cli, o.threads, "'solver.threads', else 1");
  app::add_resume_option(cli, resume, app::ResumeForm::CheckpointOrOwn);
  app::add_checkpoint_options(cli, o.checkpoint_every, o.checkpoint_every_wall_s);
  app::add_force_option(cli, o.force);
  cli.add_flag("--periodic-sides", o.periodic_sides, "periodic x and y (no side walls; sets 'pack.periodic_sides')");
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  app::Config cfg = config_path.empty() ? app::Config{} : app::Config::load(config_path);
  const app::SedimentPlan plan = app::read_sediment_plan(cfg, o);
  cfg.reject_unknown();
  app::run_sediment(plan, out, resume.path(out));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-sediment", argc, argv, body); }
