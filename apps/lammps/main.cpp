// sedrock-lammps: LAMMPS as sedrock's engine for packs beyond one machine (docs/lammps.md).
//
//   sedrock-lammps export --config CFG --stage sediment|compact [--pack pack.csv] [--grains N]
//                         [--seed N] [--periodic-sides] --out DIR
//       writes DIR/data.lammps, DIR/in.lammps, DIR/export.json: the same sedimentation (grains
//       placed as sedrock-sediment places them) or wall compaction, run as
//       `mpirun -np N lmp -in in.lammps` in DIR; the job writes DIR/final.dump and DIR/final.walls.
//   sedrock-lammps import --dump DIR/final.dump --config CFG --out DIR2 [--walls F] [--log F]
//       reads the job's result into DIR2/pack.csv (box from the recorded walls and platen),
//       DIR2/final.vtp and DIR2/summary.json (sedrock-sediment's or sedrock-compact's keys).
#include <CLI/CLI.hpp>
#include <filesystem>

#include "cli_options.hpp"
#include "run_app.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/stages/config.hpp"
#include "sedrock/stages/lammps_job.hpp"

using namespace sedrock;

namespace {

int body(int argc, char** argv) {
  CLI::App cli{"sedrock-lammps: the deposition and compaction as LAMMPS jobs, and their results back into sedrock"};
  cli.require_subcommand(1);
  std::string config_path, stage, pack_path, out, dump, walls, log;
  app::SedimentOverrides so;
  auto* ex = cli.add_subcommand("export", "write a sedrock config's sedimentation or compaction as a LAMMPS job");
  app::add_config_option(*ex, config_path, "the paper's case");
  ex->add_option("--stage", stage, "sediment or compact")->required()->check(CLI::IsMember({"sediment", "compact"}));
  ex->add_option("--pack", pack_path, "compact: the settled pack it starts from (or 'compact.pack')")->check(CLI::ExistingFile);
  ex->add_option("--grains", so.grains, "sediment: number of grains; the footprint scales, the height stays")
      ->check(CLI::Range(2L, 100'000'000L));
  app::add_seed_option(*ex, so.seed, "the grain sizes and their placement (sediment)");
  ex->add_flag("--periodic-sides", so.periodic_sides, "sediment: periodic x and y (sets 'pack.periodic_sides')");
  app::add_out_option(*ex, out, true);
  auto* im = cli.add_subcommand("import", "read a LAMMPS job's final.dump into a sedrock pack and summary");
  im->add_option("--dump", dump, "the job's final.dump")->required()->check(CLI::ExistingFile);
  im->add_option("--config", config_path, "the config the job was exported from")->check(CLI::ExistingFile);
  im->add_option("--walls", walls, "the job's record of its walls (default: final.walls beside the dump)");
  im->add_option("--log", log, "the job's LAMMPS log for its ranks and loop time (default: log.lammps beside the dump)");
  app::add_out_option(*im, out, true);
  if (const auto rc = app::parse_command_line(cli, argc, argv)) return *rc;
  app::Config cfg = config_path.empty() ? app::Config{} : app::Config::load(config_path);
  if (ex->parsed()) {
    if (stage == "sediment") {
      if (!pack_path.empty()) throw dem::InputError("'--pack' belongs to --stage compact");
      const app::SedimentPlan plan = app::read_sediment_plan(cfg, so);
      cfg.reject_unknown();
      app::export_sediment_lammps(plan, out);
    } else {
      if (so.grains > 0 || so.seed >= 0 || so.periodic_sides)
        throw dem::InputError("'--grains', '--seed' and '--periodic-sides' belong to --stage sediment");
      const std::string cfg_pack = cfg.string("compact.pack", "");
      if (pack_path.empty()) pack_path = cfg_pack;
      if (pack_path.empty()) throw dem::InputError("'compact.pack' is required (--pack FILE or 'compact.pack' in the config)");
      const app::CompactPlan plan = app::read_compact_plan(cfg, app::CompactOverrides{});
      cfg.reject_unknown();
      app::export_compact_lammps(plan, pack_path, out);
    }
    return 0;
  }
  const std::filesystem::path dir = std::filesystem::path(dump).parent_path();
  if (walls.empty()) walls = (dir / "final.walls").string();
  if (log.empty()) log = (dir / "log.lammps").string();
  app::import_lammps(dump, walls, log, cfg, out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-lammps", argc, argv, body); }
