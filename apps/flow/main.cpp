// sedrock-flow: the permeability and formation factor of a label image or a pack, along x, y, z.
//   sedrock-flow --image labels.tif [--voxel M] [--region x0 x1 y0 y1 z0 z1] [--axis x|y|z|all]
//                [--periodic] [--refine N] [--threads N] [--out DIR] [--config FILE] [--export-openfoam DIR]
//   sedrock-flow --pack pack.csv --voxel M [...]
// Exit codes: 0 every solve converged; 2 bad input; 3 a solve did not converge (the summary says
// which). Keys and flags: docs/config-reference.md; the method: docs/transport.md.
#include <iostream>

#include "command_lines.hpp"
#include "run_app.hpp"
#include "sedrock/stages/flow_options.hpp"
#include "sedrock/stages/stage_flow.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {
int body(int argc, char** argv) {
  const app::FlowCommandLine cl = app::parse_flow_command_line(argc, argv);
  if (!cl.options) return cl.exit_code;
  const app::Json summary = app::run_flow(*cl.options);
  if (!app::flow_converged(summary)) {
    std::cerr << "sedrock-flow: error: a solve did not converge (see 'converged' and 'messages' in "
              << cl.options->out << "/summary.json)\n";
    return 3;
  }
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-flow", argc, argv, body); }
