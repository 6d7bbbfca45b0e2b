// sedrock-bench: DEM throughput on the shared benchmark jobs, the same work as the LAMMPS and
// LIGGGHTS inputs beside it. Prints one JSON line with particle_steps_per_s.
//   sedrock-bench --job sed3d|sed3d-hertz|biax2d --threads N [--steps 20000] [--final FILE] [--periodic]
// sed3d:  14,000 spheres settling in a walled box (sed3d_lammps.in beside this file).
// sed3d-hertz: the same under Hertz-Mindlin (sed3d_hertz_lammps.in; docs/contact-laws.md).
// biax2d: 12,130 disks (unit thickness) in a 40 x 60 mm box, the top wall moving down at 0.5 m/s,
//         kn 8e10, kt 5.3e10 N/m (contact), e = 0.5 dashpot, no bonds (biax2d_lammps.in).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "run_app.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/system.hpp"
#include "cli_options.hpp"
#include "omp_wait_policy.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;

namespace {
int body(int argc, char** argv) {
  CLI::App cli{"sedrock DEM benchmark"};
  std::string job = "sed3d", final_path, init;
  int threads = 1;
  long steps = 20000;
  cli.add_option("--job", job, "benchmark job (sed3d)")->check(CLI::IsMember({"sed3d", "sed3d-hertz", "biax2d"}));
  cli.add_option("--threads", threads, "threads")->check(CLI::PositiveNumber);
  cli.add_option("--steps", steps, "steps")->check(CLI::PositiveNumber);
  cli.add_option("--init", init, "initial state CSV");
  double skin_m = 5e-5;
  cli.add_option("--final", final_path, "write the final state as a pack CSV");
  bool periodic = false;
  cli.add_flag("--periodic", periodic, "sed3d: periodic x and y (no side walls) instead of the walled box");
  cli.add_option("--skin", skin_m, "Verlet skin (m); the peers' inputs use 5e-5")->check(CLI::PositiveNumber);
  if (const auto rc = app::parse_command_line(cli, argc, argv)) return *rc;
  if (!final_path.empty()) {
    // Writable now, not after the whole benchmark: the temporary name write_pack_csv uses.
    const std::string probe = final_path + ".tmp";
    std::ofstream f(probe);
    if (!f || !(f << "probe") || !f.flush())
      throw dem::InputError("'--final': cannot write '" + final_path + "' (tried '" + probe + "')");
    f.close();
    std::remove(probe.c_str());
  }
  const bool sed3d = job == "sed3d" || job == "sed3d-hertz";
  if (init.empty()) init = std::string(SEDROCK_BENCH_DIR) + (sed3d ? "/sed3d_init.csv" : "/biax2d_init.csv");
  const dem::Pack pack = dem::read_pack_csv(init);
  dem::SystemConfig c;
  dem::Box box;
  c.skin_m = skin_m;  // default as the peers' "neighbor 5.0e-5 bin"
  c.threads = threads;
  if (sed3d) {
    // 14,000 spheres settling in a 5 x 5 mm walled box (no lid), peers' spring-dashpot.
    c.material.density_kg_m3 = 2650;
    c.material.kn_N_m = 100;
    c.material.kt_N_m = 66;
    c.material.gamma_n_per_s = 5.784e4;
    c.material.friction = 0.6;
    c.dt_s = 1e-6;
    if (job == "sed3d-hertz") {
      // The same grains under Hertz-Mindlin, as sed3d_hertz_lammps.in: E = 10 MPa (softened as kn
      // is), nu = 0.074, e = 0.5; dt = 0.17 of the Rayleigh time of the smallest grain.
      c.contact.model = "hertz_mindlin";
      c.contact.values = {{"youngs_modulus_Pa", 1e7}, {"poisson_ratio", 0.074}, {"restitution", 0.5}};
    }
    box.hi = {5e-3, 5e-3, 12e-3};
    if (periodic)  // the same grains in a 5 x 5 mm period: no side walls, pairs across the faces
      for (int a = 0; a < 2; ++a) {
        c.periodic[std::size_t(a)] = true;
        c.period_lo_m[std::size_t(a)] = box.lo[std::size_t(a)];
        c.period_hi_m[std::size_t(a)] = box.hi[std::size_t(a)];
      }
  } else {
    if (periodic) {
      std::cerr << "sedrock-bench: --periodic is for the sed3d job\n";
      return 2;
    }
    // biax2d, as biax2d_lammps.in: contact kn 8e10, kt 5.3e10 N/m, γn 8.22e6 1/s, μ 0.6, no gravity.
    c.dimension = 2;
    c.gravity_m_s2 = dem::Vec3::Zero();
    c.material.density_kg_m3 = 2646;
    c.material.kn_N_m = 8.0e10;
    c.material.kt_N_m = 5.3e10;
    c.material.gamma_n_per_s = 8.22e6;
    c.material.friction = 0.6;
    c.dt_s = 1.2893917e-08;  // 0.2 sqrt(m_min/kn)
    box.hi = {0.040, 0.060, 0};
  }
  dem::Pack p2 = pack;
  if (job == "biax2d") p2.dimension = 2;
  dem::System sys(c);
  sys.add_pack(p2);
  if (sed3d) {
    sys.add_box_walls(box, /*with_top=*/false);
  } else {
    sys.add_box_walls(box, /*with_top=*/true);
    sys.set_wall_velocity(3, dem::Vec3(0, -0.5, 0));  // the top wall (y+) at 0.5 m/s
  }
  sys.initialize();
  sys.set_stats_interval(1000);  // as the peers' thermo output: statistics now and then
  app::Stopwatch sw;
  sys.run(steps);
  const double secs = sw.seconds();
  if (!final_path.empty()) dem::write_pack_csv(final_path, sys.to_pack(box), "sed3d final state");
  app::Json j{{"job", job},
              {"particles", sys.size()},
              {"steps", steps},
              {"threads", threads},
              {"periodic", periodic},
              {"skin_m", skin_m},
              {"seconds", secs},
              {"particle_steps_per_s", double(sys.size()) * double(steps) / secs},
              {"omp_spincount", app::omp_spin_policy()},
              {"neighbor_builds", sys.neighbor_builds()},
              {"listed_pairs", sys.listed_pairs()},
              {"contacts", sys.stats().contacts}};
  std::cout << j.dump() << std::endl;
  return 0;
}
}  // namespace

int main(int argc, char** argv) { return app::run_app("sedrock-bench", argc, argv, body); }
