// sedrock-cracks: micro-crack fractal dimension and damage of a compression test (Sec. IV,
// Figs. 17-22, Eq. 17-20). Reads the crack record (cracks.csv) and optionally the loading curve
// (stress_strain.csv); for each state (the cracks up to an axial strain) counts the boxes the
// cracks meet over a geometric series of box sizes, fits D, and reports DP = nf/n, D(ε), D(σ̄)
// and the paper's quadratic fits. Method and choices: docs/cracks.md.
//
//   sedrock-cracks --cracks FILE [--config FILE] [--stress-strain FILE] [--bonds N] [--out DIR]
//                  [--strains LIST | --all] [--box-min M] [--box-max M] [--box-factor F]
//                  [--offsets M] [--offset-stat min|mean] [--count segments|centres] [--keep-saturated]
#include <CLI/CLI.hpp>
#include <set>
#include <string>

#include "run_app.hpp"
#include "cli_options.hpp"
#include "sedrock/stages/config.hpp"
#include "sedrock/stages/run_cracks.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {

int body(int argc, char** argv) {
  CLI::App cli{"sedrock-cracks: fractal dimension and damage of a micro-crack record (Sec. IV, Eq. 17-20)"};
  cracks::CracksOptions o;
  cli.add_option("--cracks", o.cracks_path, "crack record (cracks.csv); or the config key 'cracks'");
  cli.add_option("--stress-strain", o.ss_path, "loading curve (stress_strain.csv): stress axis, peak, σ̄ fits");
  cli.add_option("--bonds", o.bonds, "bonds at the start of loading (overrides '# n_bonds')");
  app::add_out_option(cli, o.out, false);
  cli.add_option("--strains", o.strains, "states as axial strains (fractions), comma-separated");
  cli.add_flag("--all", o.all, "one state: the whole record");
  cli.add_option("--box-min", o.box_min, "smallest box (m); default the mean crack length");
  cli.add_option("--box-max", o.box_max, "largest box (m); default the specimen's smallest extent / 8");
  cli.add_option("--box-factor", o.box_factor, "ratio of neighbouring box sizes (> 1)");
  cli.add_option("--offsets", o.offsets, "grid offsets per axis (m x m grids in 2D, m^3 in 3D)");
  cli.add_option("--offset-stat", o.stat, "min (default) or mean of N over the offsets");
  cli.add_option("--count", o.count, "segments (default: boxes the cracks meet) or centres (boxes holding a centre)");
  cli.add_flag("--keep-saturated", o.keep_saturated, "also fit sizes at which more than half of the boxes are occupied");
  std::string config_path;
  app::add_config_option(cli, config_path);
  if (const auto rc = app::parse_command_line(cli, argc, argv)) {
    return *rc;
  }
  std::set<std::string> given;
  for (const CLI::Option* opt : cli.get_options())
    if (opt->count() > 0) given.insert(opt->get_name());
  o.have_box_min = given.count("--box-min") > 0;
  o.have_box_max = given.count("--box-max") > 0;
  o.bonds_given = given.count("--bonds") > 0;
  o.strains_given = given.count("--strains") > 0;
  if (!config_path.empty()) {
    app::Config c = app::Config::load(config_path);
    cracks::read_cracks_config(c, given, o);
  }
  cracks::run_cracks(o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-cracks", argc, argv, body); }
