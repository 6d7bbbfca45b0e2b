// sedrock-compact: compaction of a settled pack (Sec. III.B). The top wall (or the walls of the
// chosen axes) moves in at a constant strain rate until the bulk volume reduction 1 - V/V0 is
// reached (H0 = max z + r, the wall starts there); gravity on; other walls fixed. The method
// "shift" instead maps z proportionally (Bryant / Bakke-Øren), for comparison.
//
//   sedrock-compact --pack FILE [--config FILE] [--out DIR] [--reduction F] [--rate 1/s]
//                   [--method wall|shift] [--axes z|x,y|x,y,z] [--threads N] [--resume [CKPT]] [--force]
#include <CLI/CLI.hpp>

#include "run_app.hpp"
#include "cli_options.hpp"
#include "sedrock/stages/config.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/stages/stage_compact.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {

int body(int argc, char** argv) {
  CLI::App cli{"sedrock-compact: compaction of a grain pack"};
  std::string pack_path, config_path, out = "out/compact";
  app::ResumeRequest resume;
  app::CompactOverrides o;
  cli.add_option("--pack", pack_path, "settled pack (pack.csv; or 'compact.pack' in the config)")->check(CLI::ExistingFile);
  app::add_config_option(cli, config_path, "the paper's Fig. 5 case");
  app::add_out_option(cli, out, false);
  cli.add_option("--reduction", o.reduction, "bulk volume reduction 1 - V/V0, a fraction in (0, 1)")
      ->check(CLI::Range(1e-9, 1.0 - 1e-9));
  cli.add_option("--rate", o.strain_rate_per_s, "wall strain rate (1/s)")->check(CLI::PositiveNumber);
  cli.add_option("--method", o.method, "wall (dynamic, default) or shift (proportional vertical shift)");
  cli.add_option("--axes", o.axes, "compaction axes, e.g. z or x,y,z");
  app::add_threads_option(cli, o.threads, "'solver.threads', else 1");
  app::add_resume_option(cli, resume, app::ResumeForm::CheckpointOrOwn);
  app::add_checkpoint_options(cli, o.checkpoint_every, o.checkpoint_every_wall_s);
  app::add_force_option(cli, o.force);
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  app::Config cfg = config_path.empty() ? app::Config{} : app::Config::load(config_path);
  {  // the input pack: --pack, else the config's 'compact.pack' (read either way: a key with its flag)
    const std::string cfg_pack = cfg.string("compact.pack", "");
    if (pack_path.empty()) pack_path = cfg_pack;
  }
  if (pack_path.empty()) throw dem::InputError("'compact.pack' is required (--pack FILE or 'compact.pack' in the config)");
  const app::CompactPlan plan = app::read_compact_plan(cfg, o);
  cfg.reject_unknown();
  app::run_compact(plan, pack_path, out, resume.path(out));
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-compact", argc, argv, body); }
