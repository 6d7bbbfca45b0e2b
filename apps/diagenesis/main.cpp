// sedrock-diagenesis: pack → voxels → Eq. 16 cement in power cells → clay → measures and images.
//   sedrock-diagenesis --pack FILE [--config FILE] [--region x0,x1,y0,y1,z0,z1] [--voxel M]
//                      [--xi X] [--zeta Z] [--kappa K | --target-porosity P] [--no-cement]
//                      [--clay-lining F] [--clay-filling F] [...] [--seed N] [--threads N] [--out DIR]
// Keys and flags: docs/config-reference.md; the stage itself: stages/src/stage_diagenesis.cpp.
#include "command_lines.hpp"
#include "run_app.hpp"
#include "sedrock/stages/diagenesis_options.hpp"
#include "sedrock/stages/stage_diagenesis.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {
int body(int argc, char** argv) {
  const app::DiagenesisCommandLine cl = app::parse_diagenesis_command_line(argc, argv);
  if (!cl.options) return cl.exit_code;
  app::run_diagenesis(*cl.options);
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-diagenesis", argc, argv, body); }
