// sedrock-reconstruct: the whole depositional chain in one process — sedimentation (Sec. III.A),
// compaction (Sec. III.B), Eq. 16 cement and clay (Sec. III.C) — each stage through the same
// code as its single-stage app (stages/src/stage_*.cpp), each in its own folder:
//   DIR/1-sediment  pack.csv, initial.vtp, final.vtp, section_xz.png, summary.json
//   DIR/2-compact   pack.csv, final.vtp, section_xz.png, summary.json
//   DIR/3-cement    labels.tif, labels.vdb, section_*.png, profiles.csv, s2.csv, summary.json
//   DIR/4-clay      the same, after clay (only when clay is asked for)
//   DIR/5-triaxial  with --test triaxial: the cemented rock's own compression test on a central
//                   sub-volume (genesis.json, bonds_geometry.csv, specimen_labels.tif,
//                   stress_strain.csv, cracks.csv, pictures, summary.json; stage_triaxial.hpp)
//   DIR/6-flow      with --flow: the final image's permeability and formation factor along x, y, z
//                   (velocity_*.vti, speed_*.png, summary.json; stages/include/sedrock/stages/stage_flow.hpp)
//   DIR/summary.json  every stage's porosity in the diagenesis region, the last as porosity_final,
//                     κ, connected porosity, specific surface and S2 of the final image, timings,
//                     seed and version
//   DIR/run.json      the config text and options of the run (what --resume continues)
//
//   sedrock-reconstruct --out DIR [--config FILE] [--grains N] [--seed N] [--threads N]
//                       [--checkpoint-every STEPS] [--checkpoint-every-wall-s S] [--force]
//                       [--test none|triaxial] [--flow]
//   sedrock-reconstruct --out DIR --resume
//   sedrock-reconstruct --out DIR [--config FILE] --dry-run   (check the config, write nothing)
//
// Without --config: the paper's Fontainebleau case at full scale (14,000 grains, 18.8% bulk volume
// reduction, ξ = ζ = 1 with κ solved for a final porosity of 18% in the golden layer). Config keys:
// docs/config-reference.md ("sedrock-reconstruct"). A stage is complete when its summary.json
// exists (written last); --resume skips complete stages and continues the first incomplete one
// from its checkpoint.bin if it left one.
#include <CLI/CLI.hpp>

#include "cli_options.hpp"
#include "run_app.hpp"
#include "sedrock/stages/chain.hpp"
#include "sedrock/stages/config.hpp"

using namespace sedrock;

namespace {

int body(int argc, char** argv) {
  CLI::App cli{"sedrock-reconstruct: grain sizes to a cemented rock image in one run (sediment, compact, cement, clay)"};
  app::ChainRequest rec;
  app::add_out_option(cli, rec.out, true);
  app::add_config_option(cli, rec.config_path, "the paper's Fontainebleau case");
  app::ResumeRequest resume;
  app::add_resume_option(cli, resume, app::ResumeForm::OwnFolder);
  cli.add_flag("--dry-run", rec.dry_run, "read and check the config and options, print the stages, write nothing");
  cli.add_option("--grains", rec.grains, "number of grains (the footprint scales, the height stays)")
      ->check(CLI::Range(2L, 100'000'000L));
  app::add_seed_option(cli, rec.seed, "every stage (grains, placement, clay, bond strengths)");
  app::add_threads_option(cli, rec.threads, "'solver.threads', else every core");
  app::add_checkpoint_options(cli, rec.checkpoint_every, rec.checkpoint_every_wall_s);
  app::add_force_option(cli, rec.force);
  cli.add_option("--test", rec.test, "the rock's own compression test after diagenesis (default: 'test', else none)")
      ->check(CLI::IsMember({"none", "triaxial"}));
  cli.add_flag("--flow", rec.flow, "the final image's permeability and formation factor (stage 6-flow; keys [flow])");
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  rec.resume = resume.given;
  for (const CLI::Option* opt : cli.get_options())
    if (opt->count() > 0) rec.given.insert(opt->get_name());
  app::run_chain(rec);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-reconstruct", argc, argv, body); }
