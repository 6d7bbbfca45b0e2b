// sedrock-biaxial: the paper's Sec. IV compression test (Figs. 13-17). A bonded specimen of disks
// (2D, biaxial) or spheres (--dim 3, triaxial) is made as PFC makes it, confined by servoed walls at
// P3, then loaded by the platens at a constant strain rate while the lateral walls keep P3; every
// broken bond is a micro-crack. Outputs in --out: stress_strain.csv, cracks.csv, specimen.csv,
// bonds.csv, initial.vtp / final.vtp (grains and bonds), PNG pictures, summary.json.
//
//   sedrock-biaxial --out DIR [--config configs/paper/fig13-17-biaxial.toml] [--scale S] [--rate 1/s]
//                   [--seed N] [--threads N] [--confining-stress PA] [--max-strain E] [--damping local|viscous]
//                   [--no-break] [--specimen PACK.csv] [--dim 2|3] [--resume] [--force]
#include "command_lines.hpp"
#include "run_app.hpp"
#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/compression_run.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {
int body(int argc, char** argv) {
  app::RunSpec spec;
  int code = 0;
  if (!app::read_run_spec(argc, argv, spec, code)) return code;
  app::run_compression(spec);
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-biaxial", argc, argv, body); }
