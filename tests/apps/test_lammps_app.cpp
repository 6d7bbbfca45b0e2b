// sedrock-lammps (docs/lammps.md): the exported jobs run by LAMMPS itself (Debian's `lammps`, which
// scripts/install-deps.sh installs), imported back, and taken by sedrock-diagenesis; the same small
// sedimentation run by both engines; and the export's and import's refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "process_util.hpp"
#include "sedrock/dem/lammps_dump.hpp"
#include "sedrock/stages/pack_measures.hpp"

using namespace process_util;
using nlohmann::json;

namespace {

const std::string kApp = SEDROCK_LAMMPS_EXE;
const std::string kSediment = SEDROCK_SEDIMENT_EXE;
const std::string kDiagenesis = SEDROCK_DIAGENESIS_EXE;
const std::string kLmp = SEDROCK_LMP_EXE;
const std::string kMpirun = SEDROCK_MPIRUN_EXE;
const std::string kConfigs = SEDROCK_CONFIG_DIR;

std::string run_dir(const std::string& name) {
  const std::string d = std::string(SEDROCK_APPS_RUN_DIR) + "/lammps_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int run(const std::vector<std::string>& args, const std::string& log) { return wait_exit(spawn(args, log)); }

/// Run `args` in folder `dir` (the LAMMPS job reads its files from there), output to dir/out.txt.
int run_in(const std::string& dir, const std::vector<std::string>& args) {
  fs::remove(dir + "/out.txt");
  return wait_exit(spawn(args, "out.txt", dir, true));
}

json summary(const std::string& dir) { return json::parse(slurp(dir + "/summary.json")); }

std::string write_config(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

bool have_lammps() { return fs::exists(kLmp); }

}  // namespace

// The whole trip at a small scale: export the sedimentation of 1,200 grains, run it with LAMMPS,
// import it; sedrock-diagenesis takes the pack, and its voxel porosity equals a direct
// rasterization of the dump's spheres; then the compaction of that pack the same way, on 2 ranks.
TEST(LammpsApp, ExportRunImportRoundTrip) {
  ASSERT_TRUE(have_lammps()) << "LAMMPS (" << kLmp << ") is not installed: bash scripts/install-deps.sh";
  const std::string d = run_dir("round_trip");
  const std::string cfg = kConfigs + "/lammps/fig4-no-spin-drag.toml";
  ASSERT_EQ(run({kApp, "export", "--config", cfg, "--stage", "sediment", "--grains", "1200", "--out", d + "/sed"},
                d + "/export.log"), 0)
      << slurp(d + "/export.log");
  const json ex = json::parse(slurp(d + "/sed/export.json"));
  EXPECT_EQ(ex["grains"], 1200);
  ASSERT_EQ(run_in(d + "/sed", {kLmp, "-in", "in.lammps"}), 0) << slurp(d + "/sed/out.txt");
  ASSERT_EQ(run({kApp, "import", "--dump", d + "/sed/final.dump", "--config", cfg, "--out", d + "/sed-imp"},
                d + "/import.log"), 0)
      << slurp(d + "/import.log");
  const json s = summary(d + "/sed-imp");
  EXPECT_EQ(s["app"], "sedrock-lammps import");
  EXPECT_EQ(s["n_grains"], 1200);
  EXPECT_TRUE(s["converged"].get<bool>()) << "the LAMMPS job halted on the settling criterion";
  EXPECT_LT(s["unbalanced_force_ratio"].get<double>(), 0.01);
  EXPECT_EQ(s["lammps"]["ranks"], 1);
  // The keys of sedrock-sediment's summary, with values that mean the same.
  for (const char* k : {"porosity_region", "porosity_layer", "pack_height_m", "pack_surface_height_m", "steps",
                        "coordination_number", "gravity_number_C", "size_curve_output", "box_m", "seed"})
    EXPECT_TRUE(s.contains(k)) << k;
  const double phi = s["porosity_region"].get<double>();
  EXPECT_GT(phi, 0.3);
  EXPECT_LT(phi, 0.5);

  // The box is the recorded walls (not the dump's shrink-wrapped bounds); the grains are the dump's.
  const sedrock::dem::Pack imported = sedrock::dem::read_pack_csv(d + "/sed-imp/pack.csv");
  const sedrock::dem::LammpsDump dump = sedrock::dem::read_lammps_dump(d + "/sed/final.dump");
  ASSERT_EQ(imported.grains.size(), dump.pack.grains.size());
  EXPECT_DOUBLE_EQ(imported.box.lo[2], 0.0);
  EXPECT_NEAR(imported.box.hi[0], std::sqrt(1200.0 / 14000.0) * 5e-3, 1e-15);
  EXPECT_EQ(imported.grains[7].id, dump.pack.grains[7].id - 1) << "ids back to sedrock's (from 0)";
  EXPECT_DOUBLE_EQ(imported.grains[7].z, dump.pack.grains[7].z);

  // sedrock-diagenesis takes it; its porosity is the dump's spheres rasterized directly.
  const std::string region = "0.3e-3,1.2e-3,0.3e-3,1.2e-3,1.0e-3,1.6e-3";
  ASSERT_EQ(run({SEDROCK_DIAGENESIS_EXE, "--pack", d + "/sed-imp/pack.csv", "--no-cement", "--region", region,
                 "--voxel", "10e-6", "--threads", "2", "--out", d + "/dia"},
                d + "/dia.log"), 0)
      << slurp(d + "/dia.log");
  sedrock::dem::Pack direct = dump.pack;
  direct.box = imported.box;
  const double phi_direct = sedrock::app::voxel_porosity(direct, {0.3e-3, 1.2e-3, 0.3e-3, 1.2e-3, 1.0e-3, 1.6e-3}, 10e-6);
  EXPECT_DOUBLE_EQ(summary(d + "/dia")["porosity_before"].get<double>(), phi_direct);

  // The compaction of the imported pack, exported and run on 2 ranks, imported.
  const std::string ccfg = write_config(d, "compact.toml",
                                        "[compact]\nreduction = 0.1\nstrain_rate_per_s = 4.0\n"
                                        "[material]\nkn_N_m = 100.0\nkt_N_m = 66.0\nfriction = 0.6\n"
                                        "gamma_n_per_s = 5.784e4\nalpha_per_s = 10.0\nspin_drag = false\n");
  ASSERT_EQ(run({kApp, "export", "--config", ccfg, "--stage", "compact", "--pack", d + "/sed-imp/pack.csv", "--out",
                 d + "/cmp"},
                d + "/export.log"), 0)
      << slurp(d + "/export.log");
  ASSERT_EQ(run_in(d + "/cmp", {kMpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", kLmp, "-in", "in.lammps"}), 0)
      << slurp(d + "/cmp/out.txt");
  ASSERT_EQ(run({kApp, "import", "--dump", d + "/cmp/final.dump", "--config", ccfg, "--out", d + "/cmp-imp"},
                d + "/import.log"), 0)
      << slurp(d + "/import.log");
  const json c = summary(d + "/cmp-imp");
  EXPECT_EQ(c["lammps"]["ranks"], 2);
  EXPECT_TRUE(c["target_reached"].get<bool>());
  EXPECT_NEAR(c["bulk_volume_reduction"].get<double>(), 0.1, 1e-3) << "the platen stops one step past the target";
  // The grains the platen pressed saw the strain: about the reduction (the top layer rearranges).
  EXPECT_NEAR(c["tracked_strain_whole"].get<double>(), 0.1, 0.03);
  EXPECT_LT(c["porosity_region"].get<double>(), phi) << "compaction lowers the porosity";
  const sedrock::dem::Pack compacted = sedrock::dem::read_pack_csv(d + "/cmp-imp/pack.csv");
  EXPECT_NEAR(compacted.box.hi[2] - compacted.box.lo[2], c["pack_height_m"].get<double>(), 1e-15);
}

// The Hertz-Mindlin law exported (docs/contact-laws.md): the job uses pair_style granular with
// LAMMPS's restitution chosen so that its Tsuji polynomial gives the damping sedrock solves for
// e = 0.5 (0.3667: LAMMPS leaves a wall at 0.49995 of its speed with it), walls whose LAMMPS
// modulus E/(2(1-nu)) is sedrock's grain-wall E*; it runs, settles and comes back; its compaction
// reports the platen's stress from Hertz's force of the final overlaps.
TEST(LammpsApp, HertzMindlinJobRoundTrip) {
  ASSERT_TRUE(have_lammps()) << "LAMMPS (" << kLmp << ") is not installed: bash scripts/install-deps.sh";
  const std::string d = run_dir("hertz");
  const std::string cfg = kConfigs + "/lammps/fig4-hertz-no-spin-drag.toml";
  ASSERT_EQ(run({kApp, "export", "--config", cfg, "--stage", "sediment", "--grains", "1200", "--out", d + "/sed"},
                d + "/export.log"), 0)
      << slurp(d + "/export.log");
  const std::string deck = slurp(d + "/sed/in.lammps");
  EXPECT_NE(deck.find("pair_style     granular\npair_coeff     * * hertz/material 10000000 0.36665"), std::string::npos)
      << deck;
  EXPECT_NE(deck.find("tangential mindlin_rescale NULL 1 0.6 damping tsuji"), std::string::npos);
  // E_wall = 2 (1 - nu) E* = E / (1 + nu) for walls of the grains' material.
  EXPECT_NE(deck.find("wall/gran granular hertz/material 9310986.96"), std::string::npos) << deck;
  ASSERT_EQ(run_in(d + "/sed", {kLmp, "-in", "in.lammps"}), 0) << slurp(d + "/sed/out.txt");
  ASSERT_EQ(run({kApp, "import", "--dump", d + "/sed/final.dump", "--config", cfg, "--out", d + "/sed-imp"},
                d + "/import.log"), 0)
      << slurp(d + "/import.log");
  const json s = summary(d + "/sed-imp");
  EXPECT_TRUE(s["converged"].get<bool>()) << "the LAMMPS job halted on the settling criterion";
  EXPECT_GT(s["porosity_region"].get<double>(), 0.3);
  EXPECT_LT(s["porosity_region"].get<double>(), 0.5);

  const std::string ccfg = write_config(d, "compact.toml",
                                        "[compact]\nreduction = 0.1\nstrain_rate_per_s = 4.0\n"
                                        "[material]\nfriction = 0.6\nalpha_per_s = 10.0\nspin_drag = false\n"
                                        "[contact]\nmodel = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1.0e7\n"
                                        "poisson_ratio = 0.074\nrestitution = 0.5\n");
  ASSERT_EQ(run({kApp, "export", "--config", ccfg, "--stage", "compact", "--pack", d + "/sed-imp/pack.csv", "--out",
                 d + "/cmp"},
                d + "/export.log"), 0)
      << slurp(d + "/export.log");
  EXPECT_NE(slurp(d + "/cmp/in.lammps").find("wall/gran/region granular hertz/material"), std::string::npos);
  ASSERT_EQ(run_in(d + "/cmp", {kLmp, "-in", "in.lammps"}), 0) << slurp(d + "/cmp/out.txt");
  ASSERT_EQ(run({kApp, "import", "--dump", d + "/cmp/final.dump", "--config", ccfg, "--out", d + "/cmp-imp"},
                d + "/import.log"), 0)
      << slurp(d + "/import.log");
  const json c = summary(d + "/cmp-imp");
  EXPECT_TRUE(c["target_reached"].get<bool>());
  EXPECT_GT(c["wall_stress_pa"].get<double>(), 0.0) << "Hertz's force of the platen's overlaps";
}

// Periodic sides: the job's boundary is periodic in x and y with the period as its box, and the
// import keeps the pack periodic with that box.
TEST(LammpsApp, PeriodicSidesRoundTrip) {
  ASSERT_TRUE(have_lammps()) << "LAMMPS (" << kLmp << ") is not installed: bash scripts/install-deps.sh";
  const std::string d = run_dir("periodic");
  const std::string cfg = kConfigs + "/lammps/fig4-no-spin-drag.toml";
  ASSERT_EQ(run({kApp, "export", "--config", cfg, "--stage", "sediment", "--grains", "600", "--periodic-sides", "--out",
                 d + "/sed"},
                d + "/export.log"), 0)
      << slurp(d + "/export.log");
  EXPECT_NE(slurp(d + "/sed/in.lammps").find("boundary       p p m"), std::string::npos);
  EXPECT_EQ(slurp(d + "/sed/in.lammps").find("xplane"), std::string::npos) << "no walls across a periodic axis";
  ASSERT_EQ(run_in(d + "/sed", {kLmp, "-in", "in.lammps"}), 0) << slurp(d + "/sed/out.txt");
  ASSERT_EQ(run({kApp, "import", "--dump", d + "/sed/final.dump", "--config", cfg, "--out", d + "/imp"}, d + "/import.log"), 0)
      << slurp(d + "/import.log");
  const sedrock::dem::Pack p = sedrock::dem::read_pack_csv(d + "/imp/pack.csv");
  EXPECT_TRUE(p.periodic[0] && p.periodic[1] && !p.periodic[2]);
  const double side = std::sqrt(600.0 / 14000.0) * 5e-3;
  EXPECT_NEAR(p.box.hi[0] - p.box.lo[0], side, 1e-15);
  EXPECT_TRUE(summary(d + "/imp")["periodic_sides"].get<bool>());
}

// The same sedimentation by both engines, from the same placement (the exporter places the grains
// as sedrock-sediment does), on 5,000 grains (a 3 mm footprint): the same height (the half-density
// surface, within 1%) and the same porosity of the column under the golden layer's footprint from
// 1 mm above the floor to 1 mm below the surface (about 10 mm³; within 0.01). The golden layer
// alone is 2.4 mm³ at this scale, and its porosity moves by up to 0.02 between runs that diverge
// grain by grain (they do within a few hundred collisions); at 14,000 grains docs/lammps.md
// measures the layer within 0.005 and the height within 1%.
TEST(LammpsApp, SameSedimentationBothEngines) {
  ASSERT_TRUE(have_lammps()) << "LAMMPS (" << kLmp << ") is not installed: bash scripts/install-deps.sh";
  const std::string d = run_dir("both_engines");
  const std::string cfg = kConfigs + "/lammps/fig4-no-spin-drag.toml";
  ASSERT_EQ(run({kSediment, "--config", cfg, "--grains", "5000", "--threads", "2", "--out", d + "/sedrock"}, d + "/sr.log"), 0)
      << slurp(d + "/sr.log");
  ASSERT_EQ(run({kApp, "export", "--config", cfg, "--stage", "sediment", "--grains", "5000", "--out", d + "/job"},
                d + "/export.log"), 0);
  ASSERT_EQ(run_in(d + "/job", {kMpirun, "--allow-run-as-root", "--oversubscribe", "-np", "2", kLmp, "-in", "in.lammps"}), 0)
      << slurp(d + "/job/out.txt");
  ASSERT_EQ(run({kApp, "import", "--dump", d + "/job/final.dump", "--config", cfg, "--out", d + "/imp"}, d + "/import.log"), 0)
      << slurp(d + "/import.log");
  const json a = summary(d + "/sedrock"), b = summary(d + "/imp");
  auto column = [](const json& s) {  // mean of the profile's 0.2 mm bins in [1 mm, surface - 1 mm]
    const double top = s["pack_surface_height_m"].get<double>();
    double sum = 0;
    int n = 0;
    for (const auto& zp : s["porosity_profile_z"]) {
      const double z = zp[0].get<double>();
      if (z >= 1e-3 && z <= top - 1e-3) {
        sum += zp[1].get<double>();
        ++n;
      }
    }
    EXPECT_GE(n, 10);
    return sum / n;
  };
  EXPECT_NEAR(column(a), column(b), 0.01);
  EXPECT_NEAR(a["pack_surface_height_m"].get<double>(), b["pack_surface_height_m"].get<double>(),
              0.01 * a["pack_surface_height_m"].get<double>());
  std::cerr << "column porosity: sedrock " << column(a) << ", LAMMPS " << column(b) << "\n";
  std::cerr << "sedrock: layer " << a["porosity_layer"] << ", height " << a["pack_surface_height_m"] << ", steps "
            << a["steps"] << "; LAMMPS: layer " << b["porosity_layer"] << ", height " << b["pack_surface_height_m"]
            << ", steps " << b["steps"] << "\n";
}

// What the job cannot express is refused, naming the key; nothing is written.
TEST(LammpsAppErrors, FeaturesLammpsCannotExpressAreRefused) {
  const std::string d = run_dir("refused");
  const std::string base = "[material]\nkn_N_m = 100.0\nkt_N_m = 66.0\ngamma_n_per_s = 5.784e4\n";
  struct Case {
    std::string stage, config, key;
  };
  const std::vector<Case> cases{
      {"sediment", base + "cohesion_N = 1e-6\n", "material.cohesion_N"},
      {"sediment", base + "beta_s = 1e-6\n", "material.beta_s"},
      {"sediment", "[pack]\nplacement = \"drop\"\n", "pack.placement"},
      {"compact", "[compact]\nmethod = \"shift\"\n", "compact.method"},
      {"compact", "[compact]\naxes = \"x,z\"\n", "compact.axes"},
      {"compact", "[compact]\nh0_rule = \"seated\"\n", "compact.h0_rule"},
  };
  // A small settled pack for the compaction cases.
  std::ofstream(d + "/pack.csv") << "# box 0 1e-3 0 1e-3 0 1e-3\nid,x,y,z,r\n0,2e-4,2e-4,1e-4,1e-4\n1,6e-4,6e-4,1e-4,1e-4\n"
                                    "2,4e-4,4e-4,3e-4,1e-4\n";
  int k = 0;
  for (const auto& c : cases) {
    const std::string cfg = write_config(d, "c" + std::to_string(k) + ".toml", c.config);
    const std::string out = d + "/job" + std::to_string(k++);
    std::vector<std::string> args{kApp, "export", "--config", cfg, "--stage", c.stage, "--grains", "2000", "--out", out};
    if (c.stage == "compact") args = {kApp, "export", "--config", cfg, "--stage", c.stage, "--pack", d + "/pack.csv", "--out", out};
    const std::string log = out + ".log";
    EXPECT_NE(run(args, log), 0) << c.key;
    EXPECT_NE(slurp(log).find("'" + c.key + "'"), std::string::npos) << c.key << ": " << slurp(log);
    EXPECT_FALSE(fs::exists(out + "/in.lammps")) << c.key;
  }
}

// The import refuses a dump that is not the job's end: no record of the walls, another number of
// grains, another step, a dump without radius, duplicate ids.
TEST(LammpsAppErrors, ImportRefusesWhatIsNotTheJobsEnd) {
  const std::string d = run_dir("import_refused");
  const std::string cfg = write_config(d, "c.toml", "[material]\nkn_N_m = 100.0\n");
  auto make_dump = [](const std::string& columns, const std::string& rows) {
    return "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff fm\n0 1e-3\n0 1e-3\n0 1e-3\n"
           "ITEM: ATOMS " + columns + "\n" + rows;
  };
  const std::string dump = make_dump("id x y z radius", "1 2e-4 2e-4 1e-4 1e-4\n2 6e-4 6e-4 1e-4 1e-4\n");
  const std::string no_radius = make_dump("id x y z", "1 2e-4 2e-4 1e-4\n2 6e-4 6e-4 1e-4\n");
  const std::string dup = make_dump("id x y z radius", "1 2e-4 2e-4 1e-4 1e-4\n1 6e-4 6e-4 1e-4 1e-4\n");
  const std::string walls = "stage = \"sediment\"\nseed = 1\nid_offset = 1\ngrains = 2\n"
                            "box_m = [0, 1e-3, 0, 1e-3, 0, 1e-3]\nperiodic = [0, 0, 0]\nsettled = 1\n"
                            "unbalanced_force_ratio = 0.005\n";
  struct Case {
    std::string name, dump, walls, expect;
  };
  const std::vector<Case> cases{
      {"no walls", dump, "", "final.walls"},
      {"good", dump, walls + "step = 100\n", ""},  // the job's end: imports
      {"step", dump, walls + "step = 99\n", "step"},
      {"count", dump, std::string(walls).replace(walls.find("grains = 2"), 10, "grains = 3") + "step = 100\n", "holds 2 grains"},
      {"radius", no_radius, walls + "step = 100\n", "radius"},
      {"duplicate", dup, walls + "step = 100\n", "appears twice"},
      {"unknown key", dump, walls + "step = 100\nplaten = 3\n", "platen"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const std::string dir = d + "/case" + std::to_string(k++);
    fs::create_directories(dir);
    std::ofstream(dir + "/final.dump") << c.dump;
    if (!c.walls.empty()) std::ofstream(dir + "/final.walls") << c.walls;
    const std::string log = dir + ".log";
    const int rc = run({kApp, "import", "--dump", dir + "/final.dump", "--config", cfg, "--out", dir + "/out"}, log);
    if (c.expect.empty()) {
      EXPECT_EQ(rc, 0) << c.name << ": " << slurp(log);
      continue;
    }
    EXPECT_NE(rc, 0) << c.name;
    EXPECT_NE(slurp(log).find(c.expect), std::string::npos) << c.name << ": " << slurp(log);
    EXPECT_FALSE(fs::exists(dir + "/out/pack.csv")) << c.name;
  }
}
