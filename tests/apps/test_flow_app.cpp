// sedrock-flow as a user runs it: a one-sphere pack in its box as a simple cubic array
// (--periodic) against the library and Zick & Homsy, the summary's contract keys, a hand-made TIFF
// with no path along one axis, a solve that cannot converge (exit 3), and bad input that is
// refused naming the field, before anything is written (FlowAppErrors.*, unit tier).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "process_util.hpp"
#include "sedrock/voxel/images.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;
using process_util::slurp;

namespace {
const std::string kFlow = SEDROCK_FLOW_EXE;

std::string run_dir(const std::string& name) {
  const std::string d = std::string(SEDROCK_APPS_RUN_DIR) + "/flow_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int run(std::vector<std::string> args, const std::string& log) {
  args.insert(args.begin(), kFlow);
  return process_util::wait_exit(process_util::spawn(args, log));
}

/// A pack of one sphere of radius r in a cube of side L (m), as `# box`.
std::string one_sphere_pack(const std::string& dir, double L, double r) {
  const std::string p = dir + "/sc.csv";
  std::ofstream f(p);
  f.precision(17);
  f << "# box 0 " << L << " 0 " << L << " 0 " << L << "\nid,x,y,z,r\n1," << L / 2 << "," << L / 2 << "," << L / 2 << "," << r << "\n";
  return p;
}

/// A label TIFF of n³ voxels of 10 µm: grain everywhere but a pore slab normal to z and one pore
/// column along x through it (a path along x; none along z).
std::string slab_tiff(const std::string& dir, int n) {
  sedrock::voxel::LabelVolume v;
  v.lattice.voxel_m = 10e-6;
  v.lattice.dims = {n, n, n};
  v.labels.assign(static_cast<std::size_t>(n) * n * n, 1);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) v.labels[v.index(i, j, n / 2)] = 0;
  const std::string p = dir + "/slab.tif";
  sedrock::voxel::write_tiff(p, v);
  return p;
}
}  // namespace

TEST(FlowApp, SimpleCubicArrayFromAPackMatchesZickAndHomsy) {
  const std::string d = run_dir("sc");
  // c = 0.216: a = L (3c/4π)^(1/3) = 0.3722 L; L = 100 µm at 4 µm: 25 voxels a side, a = 9.3 voxels.
  const double L = 100e-6, c = 0.216, a = L * std::cbrt(3 * c / (4 * M_PI));
  const std::string pack = one_sphere_pack(d, L, a);
  ASSERT_EQ(run({"--pack", pack, "--voxel", "4e-6", "--periodic", "--threads", "1", "--out", d + "/out"}, d + "/log"), 0)
      << slurp(d + "/log");
  const Json s = Json::parse(slurp(d + "/out/summary.json"));
  for (const char* key : {"permeability_m2", "permeability_darcy", "formation_factor", "connected_porosity"})
    for (const char* ax : {"x", "y", "z"}) ASSERT_TRUE(s.at(key).contains(ax)) << key << "." << ax;
  for (const char* kind : {"flow", "conduction"})
    for (const char* key : {"converged", "iterations", "residual"})
      for (const char* ax : {"x", "y", "z"}) ASSERT_TRUE(s.at(key).at(kind).contains(ax)) << key << "." << kind << "." << ax;
  for (const char* key : {"porosity", "method", "boundaries", "voxel_size_m", "wall_seconds", "version"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s.at("boundaries").at("mode"), "periodic");
  EXPECT_DOUBLE_EQ(s.at("voxel_size_m").get<double>(), 4e-6);
  // k = 2a²/(9cK), K = 7.442: the staircase sphere at 9 voxels a radius is 3-5% low (test_transport).
  const double k_zh = 2 * a * a / (9 * c * 7.442);
  for (const char* ax : {"x", "y", "z"}) {
    const double k = s.at("permeability_m2").at(ax).get<double>();
    EXPECT_LT(k, k_zh);
    EXPECT_GT(k, 0.9 * k_zh) << ax;
    EXPECT_NEAR(s.at("permeability_darcy").at(ax).get<double>(), k / 9.869233e-13, 1e-9 * k / 9.869233e-13);
    EXPECT_TRUE(s.at("converged").at("flow").at(ax).get<bool>());
    // flow.tau = auto (the default): a τ+ chosen for each axis, in [0.55, 3] (stokes_lbm.hpp).
    const double tau = s.at("tau_plus").at(ax).get<double>();
    EXPECT_GE(tau, 0.55) << ax;
    EXPECT_LE(tau, 3.0) << ax;
  }
  // The cubic array is isotropic: the three axes agree to the solver's tolerance.
  EXPECT_NEAR(s["permeability_m2"]["x"].get<double>() / s["permeability_m2"]["z"].get<double>(), 1.0, 1e-4);
  for (const char* f : {"velocity_x.vti", "speed_z.png", "summary.json"}) EXPECT_TRUE(fs::is_regular_file(d + "/out/" + f)) << f;
  EXPECT_TRUE(process_util::temporaries(d + "/out").empty());
}

TEST(FlowApp, NoPathGivesZeroPermeabilityAndSaysSo) {
  const std::string d = run_dir("slab");
  const std::string tif = slab_tiff(d, 12);
  ASSERT_EQ(run({"--image", tif, "--threads", "1", "--out", d + "/out"}, d + "/log"), 0) << slurp(d + "/log");
  const Json s = Json::parse(slurp(d + "/out/summary.json"));
  EXPECT_EQ(s["permeability_m2"]["z"].get<double>(), 0.0);
  EXPECT_TRUE(s["formation_factor"]["z"].is_null());
  EXPECT_GT(s["permeability_m2"]["x"].get<double>(), 0.0);
  EXPECT_NE(s["messages"]["z"].get<std::string>().find("no connected pore path"), std::string::npos);
  EXPECT_EQ(s["iterations"]["flow"]["z"].get<long>(), 0);
  EXPECT_EQ(s["boundaries"]["mode"], "reservoirs");
  EXPECT_NEAR(s["formation_factor"]["x"].get<double>(), 12.0, 1e-6);  // F = 1/φ, φ = 1/12
}

TEST(FlowApp, ASolveThatDoesNotConvergeExitsThreeAndSaysSo) {
  const std::string d = run_dir("noconv");
  const std::string pack = one_sphere_pack(d, 60e-6, 20e-6);
  {
    std::ofstream f(d + "/cfg.toml");
    f << "[flow]\nmax_steps = 20\ncheck_every = 10\ntolerance = 1e-12\naxis = \"x\"\n";
  }
  EXPECT_EQ(run({"--pack", pack, "--voxel", "4e-6", "--periodic", "--config", d + "/cfg.toml", "--out", d + "/out"}, d + "/log"), 3);
  const Json s = Json::parse(slurp(d + "/out/summary.json"));
  EXPECT_FALSE(s["converged"]["flow"]["x"].get<bool>());
  EXPECT_EQ(s["iterations"]["flow"]["x"].get<long>(), 20);
  EXPECT_NE(slurp(d + "/log").find("did not converge"), std::string::npos);
}

TEST(FlowAppErrors, BadInputIsRefusedNamingTheFieldBeforeAnyWrite) {
  const std::string d = run_dir("errors");
  const std::string pack = one_sphere_pack(d, 60e-6, 20e-6);
  const std::string tif = slab_tiff(d, 8);
  {
    std::ofstream f(d + "/unknown.toml");
    f << "[flow]\ntau = 1.0\ntaux = 2\n";
    std::ofstream g(d + "/tau.toml");
    g << "[flow]\ntau = 0.5\n";
    std::ofstream w(d + "/tau_word.toml");
    w << "[flow]\ntau = \"fast\"\n";
    std::ofstream m(d + "/memory.toml");
    m << "[flow]\nmax_memory_bytes = 1000\n";
    std::ofstream t(d + "/truncated.tif");
    t << slurp(tif).substr(0, 200);
  }
  // An earlier run's summary in the output folder must survive every refused run.
  fs::create_directories(d + "/out");
  { std::ofstream(d + "/out/summary.json") << "{\"earlier\": true}\n"; }
  {  // ... the folder of an earlier, finished run (its manifest lists the summary; docs/file-formats.md)
    std::ofstream(d + "/out/.sedrock-run.json") << "{\"writer\": \"sedrock-flow\", \"complete\": true, \"files\": [\"summary.json\"]}\n";
  }
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases{
      {{"--out", d + "/out"}, "'image'"},
      {{"--pack", pack, "--image", tif, "--out", d + "/out"}, "exactly one"},
      {{"--pack", pack, "--out", d + "/out"}, "'voxel'"},
      {{"--pack", pack, "--voxel", "nan", "--out", d + "/out"}, "--voxel"},
      {{"--pack", pack, "--voxel", "-4e-6", "--out", d + "/out"}, "--voxel"},
      {{"--pack", pack, "--voxel", "4e-6", "--region", "0", "1", "0", "1e-5", "0", "1e-5", "--out", d + "/out"}, "region"},
      {{"--pack", pack, "--voxel", "4e-6", "--region", "3e-5", "1e-5", "0", "6e-5", "0", "6e-5", "--out", d + "/out"}, "region"},
      {{"--pack", pack, "--voxel", "4e-6", "--config", d + "/unknown.toml", "--out", d + "/out"}, "flow.taux"},
      {{"--pack", pack, "--voxel", "4e-6", "--config", d + "/tau.toml", "--out", d + "/out"}, "flow.tau"},
      {{"--pack", pack, "--voxel", "4e-6", "--config", d + "/tau_word.toml", "--out", d + "/out"}, "flow.tau"},
      {{"--pack", pack, "--voxel", "4e-6", "--config", d + "/memory.toml", "--out", d + "/out"}, "needs about"},
      {{"--image", d + "/truncated.tif", "--out", d + "/out"}, "truncated.tif"},
      {{"--image", d + "/missing.tif", "--out", d + "/out"}, "missing.tif"},
      {{"--image", tif, "--region", "0", "1e-3", "0", "8e-5", "0", "8e-5", "--out", d + "/out"}, "region"},
      {{"--image", tif, "--axis", "w", "--out", d + "/out"}, "--axis"},
  };
  for (const auto& c : cases) {
    const std::string log = d + "/case.log";
    fs::remove(log);
    EXPECT_NE(run(c.args, log), 0) << c.expect;
    EXPECT_NE(slurp(log).find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << slurp(log);
  }
  EXPECT_EQ(slurp(d + "/out/summary.json"), "{\"earlier\": true}\n");
}
