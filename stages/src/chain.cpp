// The chain of sedrock-reconstruct (chain.hpp).
#include "sedrock/stages/chain.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "sedrock/stages/config.hpp"
#include "sedrock/stages/diagenesis_options.hpp"
#include "sedrock/stages/flow_options.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/geometry.hpp"
#include "sedrock/stages/stage_compact.hpp"
#include "sedrock/stages/stage_diagenesis.hpp"
#include "sedrock/stages/stage_flow.hpp"
#include "sedrock/stages/stage_sediment.hpp"
#include "sedrock/stages/stage_triaxial.hpp"
#include "sedrock/stages/output_folder.hpp"
#include "sedrock/stages/summary.hpp"

using namespace sedrock;  // the chain's code reads as the app's did
using app::Json;
namespace fs = std::filesystem;

namespace {


/// The built-in default: the paper's Fontainebleau case (Figs. 4, 5, 9, 10), full scale.
const char* const kDefaultConfig = R"(# sedrock-reconstruct built-in default: the paper's Fontainebleau case.
seed = 1
[diagenesis]
xi = 1.0
zeta = 1.0
target_porosity = 0.18
region = "layer"
)";

const char* const kStages[6] = {"1-sediment", "2-compact", "3-cement", "4-clay", "5-triaxial", "6-flow"};

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw dem::InputError("cannot read '" + path + "'");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

Json read_json(const std::string& path) {
  try {
    return Json::parse(slurp(path));
  } catch (const Json::exception& e) {
    throw dem::InputError("'" + path + "' is not valid JSON (" + e.what() + ")");
  }
}

bool complete(const std::string& dir) { return fs::is_regular_file(dir + "/summary.json"); }

/// What the command line asked for, as run.json keeps it.
struct RunRecord {
  std::string config_text, config_file;
  long grains = -1, seed = -1, checkpoint_every = -1;
  int threads = 0;
  double checkpoint_every_wall_s = -1;
  bool force = false;
  std::string test;  ///< --test: "none", "triaxial", or empty (the config's 'test', else none)
  bool flow = false; ///< --flow: the transport stage (also the config's 'flow.enabled')

  Json to_json() const {
    return {{"config_file", config_file}, {"config_text", config_text}, {"grains", grains}, {"seed", seed},
            {"threads", threads}, {"checkpoint_every", checkpoint_every},
            {"checkpoint_every_wall_s", checkpoint_every_wall_s}, {"force", force}, {"test", test}, {"flow", flow}};
  }
  static RunRecord from_json(const Json& j, const std::string& path) {
    RunRecord r;
    try {
      r.config_file = j.at("config_file").get<std::string>();
      r.config_text = j.at("config_text").get<std::string>();
      r.grains = j.at("grains").get<long>();
      r.seed = j.at("seed").get<long>();
      r.threads = j.at("threads").get<int>();
      r.checkpoint_every = j.at("checkpoint_every").get<long>();
      r.checkpoint_every_wall_s = j.at("checkpoint_every_wall_s").get<double>();
      r.force = j.at("force").get<bool>();
      r.test = j.value("test", std::string());  // records of runs before --test existed
      r.flow = j.value("flow", false);           // records of runs before --flow existed
    } catch (const Json::exception& e) {
      throw dem::InputError("'" + path + "' is not a sedrock-reconstruct run record (" + e.what() + ")");
    }
    return r;
  }
};

/// The chain's plans, read from one config; unknown keys rejected before any stage runs.
struct ChainPlan {
  app::SedimentPlan sediment;
  app::CompactPlan compact;
  app::DiagenesisOptions diagenesis;
  std::string region_rule = "layer";  ///< layer, paper_region, pack, or "region_m" (given)
  double clay_total = 0;
  bool triaxial = false;              ///< --test triaxial (or test = "triaxial")
  app::TriaxialPlan test;
  bool flow = false;                  ///< --flow (or flow.enabled = true)
  app::FlowOptions flow_options;      ///< the [flow] keys (image and out set per run)
};

/// Reads the plans of `rec`; a fresh run's thread count, when neither the command line nor
/// solver.threads gives one, is every core of this machine, and goes into `rec` (a resumed run
/// keeps it, so that it continues the same trajectory on any machine).
ChainPlan read_chain(RunRecord& rec) {
  app::Config cfg = app::Config::parse(rec.config_text, rec.config_file.empty() ? "(built-in default)" : rec.config_file);
  if (rec.threads <= 0 && !cfg.has("solver.threads"))
    rec.threads = int(std::clamp<unsigned>(std::thread::hardware_concurrency(), 1u, unsigned(app::kMaxThreads)));
  const int threads = rec.threads;
  ChainPlan c;
  app::SedimentOverrides so;
  so.seed = rec.seed;
  so.grains = rec.grains;
  so.threads = threads;
  so.force = rec.force;
  so.checkpoint_every = rec.checkpoint_every;
  so.checkpoint_every_wall_s = rec.checkpoint_every_wall_s;
  c.sediment = app::read_sediment_plan(cfg, so);
  app::CompactOverrides co;
  co.threads = threads;
  co.force = rec.force;
  co.checkpoint_every = rec.checkpoint_every;
  co.checkpoint_every_wall_s = rec.checkpoint_every_wall_s;
  c.compact = app::read_compact_plan(cfg, co);
  if (c.compact.method != "wall" && c.compact.method != "shift")
    throw dem::InputError("'compact.method' must be wall or shift");
  app::DiagenesisOptions& d = c.diagenesis;
  d.target_porosity = 0.18;  // the built-in aim, unless the config gives κ or a target
  d.cement.kappa = 0.435;
  const bool kappa_given = cfg.has("diagenesis.kappa");
  app::read_diagenesis_config(cfg, "diagenesis.", false, d);
  const bool cement_off = cfg.has("diagenesis.cement") && !d.cement_enabled;
  if ((kappa_given || cement_off) && !cfg.has("diagenesis.target_porosity")) d.target_porosity.reset();
  d.seed = c.sediment.setup.seed;  // one seed for the chain
  if (cfg.has("diagenesis.seed"))
    throw dem::InputError("'diagenesis.seed': the chain has one seed, the top-level 'seed' (or --seed)");
  c.region_rule = cfg.string("diagenesis.region", "layer");
  if (cfg.has("diagenesis.region_m")) {
    if (cfg.has("diagenesis.region")) throw dem::InputError("'diagenesis.region' and 'diagenesis.region_m' exclude each other");
    c.region_rule = "region_m";
  } else if (c.region_rule != "layer" && c.region_rule != "paper_region" && c.region_rule != "pack") {
    throw dem::InputError("'diagenesis.region' must be layer, paper_region or pack, got '" + c.region_rule + "'");
  }
  if (d.threads == 0) d.threads = c.sediment.system.threads;  // the DEM stages' count
  const std::string cfg_test = cfg.string("test", "none");  // read (and checked) even when --test overrides it
  const std::string test = rec.test.empty() ? cfg_test : rec.test;
  if (test != "none" && test != "triaxial") throw dem::InputError("'test' must be none or triaxial, got '" + test + "'");
  c.triaxial = test == "triaxial";
  c.test = app::read_triaxial_plan(cfg, c.sediment.system.threads, c.sediment.setup.seed, rec.checkpoint_every, rec.checkpoint_every_wall_s,
                                   rec.force, d.voxel_m);
  const bool cfg_flow = cfg.boolean("flow.enabled", false);  // read even when --flow is given
  c.flow = rec.flow || cfg_flow;
  app::read_flow_config(cfg, false, c.flow_options);
  if (c.flow_options.threads == 0) c.flow_options.threads = threads;
  cfg.reject_unknown();
  c.flow_options.image = "(the final image)";  // set below; the check needs a name
  app::check_flow_options(c.flow_options);
  d.pack = "(the compacted pack)";  // set per stage below; the check needs a name
  app::check_diagenesis_options(d);
  c.clay_total = d.clay.lining_fraction + d.clay.filling_fraction;
  if (c.clay_total >= 1)
    throw dem::InputError("'diagenesis.clay': lining plus filling fractions " + std::to_string(c.clay_total) +
                          " fill the whole bulk volume; they must fit in the pores");
  if (d.target_porosity && *d.target_porosity + c.clay_total >= 1)
    throw dem::InputError("'diagenesis.target_porosity' plus the clay fractions is " +
                          std::to_string(*d.target_porosity + c.clay_total) + ", not a porosity below 1");
  return c;
}

/// The diagenesis region for the compacted pack's box (and its periodic axes).
app::Region diagenesis_region(const ChainPlan& c, const dem::Pack& compacted) {
  if (c.region_rule == "region_m") {
    const auto& r = *c.diagenesis.region_m;
    return {r[0], r[1], r[2], r[3], r[4], r[5]};
  }
  if (c.region_rule == "paper_region") return app::paper_region(compacted.box);
  if (c.region_rule == "pack")
    return {compacted.box.lo[0], compacted.box.hi[0], compacted.box.lo[1], compacted.box.hi[1], compacted.box.lo[2],
            compacted.box.hi[2]};
  return app::paper_layer(compacted.box, compacted.periodic);
}

/// @brief The later stages' checks on the sizes the earlier stages will produce (issue 21, class 3),
/// before anything is written: the compacted bed is estimated from the grains' volume (a settled
/// solid fraction of 0.60, then the compaction's reduction of the height), 10% taller to spare a
/// valid run; the diagenesis region in it must be non-empty, inside its footprint and below its
/// estimated top, with a voxel lattice the machine can hold (voxel::make_lattice's checks), and the
/// triaxial sub-volume must fit (the stage's own check). Throws dem::InputError naming the key.
void check_chain_estimates(const ChainPlan& c) {
  const auto& st = c.sediment.setup;
  const double area = st.box.extent(0) * st.box.extent(1);
  const double solid_m3 = double(st.n_grains) * 4.0 / 3.0 * M_PI * st.sizes.mean_r3();
  const double height = 1.1 * solid_m3 / (area * 0.60) * (1 - c.compact.plan.target_reduction);
  dem::Pack bed;  // the estimated compacted bed: its box, and one grain of r_max at its top
  bed.dimension = 3;
  bed.has_box = true;
  bed.box = st.box;
  bed.box.hi[2] = st.box.lo[2] + height;
  bed.periodic = {st.periodic_sides, st.periodic_sides, false};
  const double r = st.sizes.r_max_m;
  bed.grains.push_back({0, 0.5 * (bed.box.lo[0] + bed.box.hi[0]), 0.5 * (bed.box.lo[1] + bed.box.hi[1]), bed.box.hi[2] - r, r});
  const app::Region reg = diagenesis_region(c, bed);
  const std::string key = c.region_rule == "region_m" ? "'diagenesis.region_m'" : "'diagenesis.region' (" + c.region_rule + ")";
  const char* names[3] = {"x", "y", "z"};
  std::ostringstream bed_text;
  bed_text << st.box.extent(0) * 1e3 << " x " << st.box.extent(1) * 1e3 << " mm, about " << height * 1e3 << " mm high";
  for (int a = 0; a < 3; ++a) {
    const double lo = reg[std::size_t(2 * a)], hi = reg[std::size_t(2 * a + 1)];
    if (!(lo < hi))
      throw dem::InputError(key + " is empty along " + names[a] + " (" + std::to_string(lo) + " .. " + std::to_string(hi) +
                            " m) in the compacted bed these grains will make (" + bed_text.str() +
                            "); use more grains or another region");
    const double blo = bed.box.lo[std::size_t(a)], bhi = bed.box.hi[std::size_t(a)];
    const double tol = 1e-9 * (bhi - blo);
    if (lo < blo - tol || hi > bhi + tol)
      throw dem::InputError(key + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "] m along " + names[a] +
                            " lies outside the compacted bed these grains will make (" + bed_text.str() +
                            "); use more grains or another region");
  }
  voxel::VoxelLattice lattice;
  try {
    lattice = voxel::make_lattice(voxel::box_from_region(reg), c.diagenesis.voxel_m);
  } catch (const voxel::InputError& e) {
    throw dem::InputError("'diagenesis.voxel_m' = " + std::to_string(c.diagenesis.voxel_m) + " m over the region " + key +
                          ": " + e.what());
  }
  if (c.triaxial) (void)app::triaxial_sub_volume(c.test, bed);
  if (c.flow) {
    // The flow stage's memory on the final image (the region's lattice, refined), at the least
    // porosity it can have (the target's, else none: cement may close every pore), so that only a
    // solve that could never fit is refused here; the stage checks again on the real image.
    std::array<std::int64_t, 3> dims = lattice.dims;
    for (auto& n : dims) n *= c.flow_options.refine;
    try {
      app::check_flow_memory(c.flow_options, dims, c.diagenesis.target_porosity.value_or(0.0),
                             "take a smaller 'diagenesis.region', a coarser 'diagenesis.voxel_m' or a smaller 'flow.refine'");
    } catch (const voxel::InputError& e) {
      throw dem::InputError(std::string("stage 6-flow on the region ") + key + " at 'diagenesis.voxel_m' = " +
                            std::to_string(c.diagenesis.voxel_m) + " m (refined " + std::to_string(c.flow_options.refine) +
                            " times): " + e.what());
    }
  }
}

/// A stage's porosity in the chain's region, kept beside the stage's outputs (region.json) so that
/// a resumed chain reports it without measuring again.
double region_porosity(const std::string& dir, const dem::Pack& pack, const app::Region& region, double voxel_m) {
  const std::string path = dir + "/region.json";
  if (fs::is_regular_file(path)) {
    const Json j = read_json(path);
    if (j.value("region_m", Json()) == app::region_json(region) && j.value("voxel_m", 0.0) == voxel_m)
      return j.at("porosity").get<double>();
  }
  const double phi = app::voxel_porosity(pack, region, voxel_m);
  dem::write_file_atomic(path, Json{{"region_m", app::region_json(region)}, {"voxel_m", voxel_m}, {"porosity", phi}}.dump(2) + "\n");
  return phi;
}

/// A complete stage's output that a later stage reads: its absence is a clear error.
void require_output(const std::string& dir, const std::string& file) {
  if (!fs::is_regular_file(dir + "/" + file))
    throw dem::InputError("stage '" + fs::path(dir).filename().string() + "' is missing its output '" + dir + "/" +
                          file + "', which the next stage reads; remove '" + dir +
                          "/summary.json' to run that stage again with --resume");
}

void banner(int k, int n, const std::string& what, bool skipped) {
  std::cerr << "[reconstruct] stage " << k << "/" << n << ": " << what << (skipped ? " (complete, skipped)" : "") << "\n";
}

}  // namespace

namespace {

/// One sedrock-reconstruct run: its record (run.json), its plan, its stage folders, and what the
/// stages hand on; run_chain() calls the stages in order.
struct ChainRun {
  const app::ChainRequest& r;
  RunRecord rec;
  ChainPlan chain;
  bool with_clay = false;
  int n_stages = 0;
  std::string d1, d2, d3, d4, d5, d6;  ///< the stage folders (kStages)
  dem::Pack settled, compacted;
  app::Region region{};
  double voxel_m = 0, phi_sediment = 0, phi_compact = 0;
  app::DiagenesisOptions cement;  ///< stage 3's options (stage 4 starts from its image)
  Json s3, s5, s6;                ///< the summaries of stages 3, 5, 6

  ChainRun(const app::ChainRequest& request, RunRecord record)
      : r(request), rec(std::move(record)), chain(read_chain(rec)) {  // every stage's keys checked before anything runs
    with_clay = chain.clay_total > 0;
    n_stages = 3 + int(with_clay) + int(chain.triaxial) + int(chain.flow);
    d1 = r.out + "/" + kStages[0], d2 = r.out + "/" + kStages[1], d3 = r.out + "/" + kStages[2];
    d4 = r.out + "/" + kStages[3], d5 = r.out + "/" + kStages[4], d6 = r.out + "/" + kStages[5];
  }
  /// --dry-run: what the stages would do.
  void print_plan() const;
  /// 1-2: sedimentation and compaction (each skipped when complete), their sections and porosities.
  void dem_stages();
  /// The stages must agree: cement only fills pore space, and clay needs room after it.
  void check_stages_agree() const;
  /// 3-4: the cement of Eq. 16 and the clay.
  void image_stages();
  void triaxial_stage();
  void flow_stage();
  /// The chain's summary, from the stages' own summaries on disk.
  Json summary_json(double seconds) const;
};

/// The run's record: the request's config and options, or with --resume the ones in run.json
/// (options given again are refused).
RunRecord chain_record(const app::ChainRequest& r, const std::string& record_path) {
  RunRecord rec;
  rec.grains = r.grains;
  rec.seed = r.seed;
  rec.threads = r.threads;
  rec.checkpoint_every = r.checkpoint_every;
  rec.checkpoint_every_wall_s = r.checkpoint_every_wall_s;
  rec.force = r.force;
  rec.test = r.test;
  rec.flow = r.flow;
  if (r.resume) {
    for (const char* flag : {"--config", "--grains", "--seed", "--threads", "--checkpoint-every",
                             "--checkpoint-every-wall-s", "--force", "--test", "--flow"})
      if (r.given.count(flag))
        throw dem::InputError(std::string("'") + flag + "': --resume continues with the run's own config and options (" +
                              record_path + ")");
    if (!fs::is_regular_file(record_path))
      throw dem::InputError("'--resume': '" + record_path + "' is missing: '" + r.out + "' holds no sedrock-reconstruct run");
    rec = RunRecord::from_json(read_json(record_path), record_path);
  } else {
    if (fs::exists(record_path))
      throw dem::InputError("'--out': '" + r.out + "' already holds a run (" + record_path +
                            "); continue it with --resume or choose another folder");
    rec.config_file = r.config_path;
    rec.config_text = !r.config_text.empty() ? r.config_text : r.config_path.empty() ? kDefaultConfig : slurp(r.config_path);
  }
  return rec;
}

void ChainRun::print_plan() const {
  const auto& st = chain.sediment.setup;
  std::cout << "sedrock-reconstruct: config " << (rec.config_file.empty() ? "(built-in default)" : rec.config_file)
            << " is valid\n  1-sediment: " << st.n_grains << " grains, seed " << st.seed << ", box "
            << st.box.extent(0) * 1e3 << " x " << st.box.extent(1) * 1e3 << " mm"
            << (st.periodic_sides ? " (periodic sides)" : "") << "\n  2-compact: " << chain.compact.method
            << ", reduction " << chain.compact.plan.target_reduction << "\n  3-cement: xi " << chain.diagenesis.cement.xi
            << ", zeta " << chain.diagenesis.cement.zeta << ", "
            << (chain.diagenesis.target_porosity ? "kappa solved for a final porosity of " +
                                                       std::to_string(*chain.diagenesis.target_porosity)
                                                 : "kappa " + std::to_string(chain.diagenesis.cement.kappa))
            << ", region " << chain.region_rule << ", voxel " << chain.diagenesis.voxel_m * 1e6 << " um\n";
  if (chain.clay_total > 0) std::cout << "  4-clay: " << chain.clay_total << " of the bulk volume\n";
  if (chain.triaxial)
    std::cout << "  5-triaxial: P3 " << chain.test.test.confining_stress_pa << " Pa, rate "
              << chain.test.test.strain_rate_per_s << " 1/s, cement bonds from the stage-3 image\n";
  if (chain.flow)
    std::cout << "  6-flow: permeability and formation factor of the final image along "
              << (chain.flow_options.axes.size() == 3 ? std::string("x, y, z") : std::string(1, "xyz"[chain.flow_options.axes[0]]))
              << (chain.flow_options.periodic ? " (periodic cell)" : " (between reservoirs)") << "\n";
}

void ChainRun::dem_stages() {
  banner(1, n_stages, "sedimentation", complete(d1));
  if (!complete(d1)) {
    const std::string ck = d1 + "/checkpoint.bin";
    app::run_sediment(chain.sediment, d1, r.resume && fs::is_regular_file(ck) ? ck : "");
  }
  require_output(d1, "pack.csv");
  settled = dem::read_pack_csv(d1 + "/pack.csv");
  // 2. Compaction.
  banner(2, n_stages, "compaction", complete(d2));
  if (!complete(d2)) {
    const std::string ck = d2 + "/checkpoint.bin";
    app::run_compact(chain.compact, d1 + "/pack.csv", d2, r.resume && fs::is_regular_file(ck) ? ck : "");
  }
  require_output(d2, "pack.csv");
  compacted = dem::read_pack_csv(d2 + "/pack.csv");
  region = diagenesis_region(chain, compacted);
  voxel_m = chain.diagenesis.voxel_m;
  phi_sediment = region_porosity(d1, settled, region, voxel_m);
  phi_compact = region_porosity(d2, compacted, region, voxel_m);
  if (!fs::is_regular_file(d1 + "/section_xz.png")) {
    const app::Region whole{settled.box.lo[0], settled.box.hi[0], settled.box.lo[1], settled.box.hi[1],
                            settled.box.lo[2], dem::pack_top(settled)};
    app::write_section_png(settled, whole, 1, 10e-6, d1 + "/section_xz.png");
  }
  if (!fs::is_regular_file(d2 + "/section_xz.png")) {
    const app::Region whole{compacted.box.lo[0], compacted.box.hi[0], compacted.box.lo[1], compacted.box.hi[1],
                            compacted.box.lo[2], compacted.box.hi[2]};
    app::write_section_png(compacted, whole, 1, 10e-6, d2 + "/section_xz.png");
  }
}

void ChainRun::check_stages_agree() const {
  const app::DiagenesisOptions& d = chain.diagenesis;
  if (d.target_porosity && *d.target_porosity + chain.clay_total >= phi_compact)
    throw dem::InputError("'diagenesis.target_porosity' " + std::to_string(*d.target_porosity) +
                          (with_clay ? " plus the clay fractions " + std::to_string(chain.clay_total) : std::string()) +
                          " is not below the compacted porosity " + std::to_string(phi_compact) +
                          " of the diagenesis region: cement only fills pore space (stages 1-2 are kept in '" + r.out + "')");
  if (!d.target_porosity && chain.clay_total >= phi_compact)
    throw dem::InputError("'diagenesis.clay': lining plus filling fractions " + std::to_string(chain.clay_total) +
                          " do not fit in the compacted porosity " + std::to_string(phi_compact) + " of the region");

}

void ChainRun::image_stages() {
  const app::DiagenesisOptions& d = chain.diagenesis;
  // 3. Cement (κ given, or solved so that cement then clay end at the target).
  banner(3, n_stages, "cementation (Eq. 16)", complete(d3));
  cement = d;
  cement.pack = d2 + "/pack.csv";
  cement.out = d3;
  cement.region_m = std::array<double, 6>{region[0], region[1], region[2], region[3], region[4], region[5]};
  cement.clay.lining_fraction = cement.clay.filling_fraction = 0;
  if (d.target_porosity) cement.target_porosity = *d.target_porosity + chain.clay_total;
  cement.write_vdb = cement.write_vdb || with_clay;  // the clay stage starts from it
  cement.write_tiff = cement.write_tiff || (chain.flow && !with_clay);  // the flow stage reads it
  if (!complete(d3)) app::run_diagenesis(cement);
  if (with_clay) require_output(d3, "labels.vdb");
  // 4. Clay, on the cemented image.
  if (with_clay) {
    banner(4, n_stages, "clay", complete(d4));
    app::DiagenesisOptions clay = d;
    clay.pack = cement.pack;
    clay.out = d4;
    clay.region_m = cement.region_m;
    clay.cement_enabled = false;
    clay.target_porosity.reset();
    clay.start_image = d3 + "/labels.vdb";
    clay.write_tiff = clay.write_tiff || chain.flow;
    if (!complete(d4)) app::run_diagenesis(clay);
  }

}

void ChainRun::triaxial_stage() {
  // 5. The rock's own compression test, its bonds from stage 3's cement (clay carries no load).
  if (chain.triaxial) {
    banner(n_stages, n_stages, "triaxial test of the cemented rock", complete(d5));
    if (!complete(d5)) {
      voxel::CementParams cp;
      cp.xi = s3.at("xi").get<double>();
      cp.zeta = s3.at("zeta").get<double>();
      cp.kappa = s3.at("kappa").is_null() ? 0.0 : s3.at("kappa").get<double>();
      app::run_triaxial(chain.test, compacted, cp, d5);
    }
    s5 = read_json(d5 + "/summary.json");
  }
}

void ChainRun::flow_stage() {
  // 6. Transport: the final image between reservoirs along each axis; a lateral axis is periodic
  // where the compacted pack is periodic and the region spans its whole period.
  if (chain.flow) {
    banner(n_stages, n_stages, "permeability and formation factor", complete(d6));
    const std::string image = (with_clay ? d4 : d3) + "/labels.tif";
    require_output(with_clay ? d4 : d3, "labels.tif");
    if (!complete(d6)) {
      app::FlowOptions f = chain.flow_options;
      f.image = image;
      f.out = d6;
      for (int a = 0; a < 2; ++a)  // the image spans a periodic axis whole (paper_layer)
        f.image_periodic[a] = compacted.periodic[a] && std::abs(region[2 * a] - compacted.box.lo[a]) < 0.5 * voxel_m &&
                              std::abs(region[2 * a + 1] - compacted.box.hi[a]) < 0.5 * voxel_m;
      app::run_flow(f);
    }
    s6 = read_json(d6 + "/summary.json");
  }

}

Json ChainRun::summary_json(double seconds) const {
  const app::DiagenesisOptions& d = chain.diagenesis;
  // The chain's summary, assembled from the stages' own summaries on disk.
  const Json s1 = read_json(d1 + "/summary.json"), s2 = read_json(d2 + "/summary.json");
  const Json last = with_clay ? read_json(d4 + "/summary.json") : s3;
  Json stages = Json::array();
  auto stage_json = [](const char* name, const std::string& folder, const Json& s, double phi) {
    return Json{{"stage", name}, {"folder", folder}, {"porosity", phi}, {"wall_seconds", s.value("wall_seconds", 0.0)}};
  };
  stages.push_back(stage_json("sediment", kStages[0], s1, phi_sediment));
  stages.push_back(stage_json("compact", kStages[1], s2, phi_compact));
  stages.push_back(stage_json("cement", kStages[2], s3, s3.at("porosity_after").get<double>()));
  if (with_clay) stages.push_back(stage_json("clay", kStages[3], last, last.at("porosity_after").get<double>()));
  if (chain.triaxial) {
    Json st = stage_json("triaxial", kStages[4], s5, s5.value("porosity_3d", 0.0));
    st.erase("porosity");
    stages.push_back(st);
  }
  if (chain.flow) stages.push_back(stage_json("flow", kStages[5], s6, s6.at("porosity").get<double>()));
  double total = 0;
  for (const auto& st : stages) total += st["wall_seconds"].get<double>();
  Json summary{{"app", "sedrock-reconstruct"},
               {"seed", chain.sediment.setup.seed},
               {"n_grains", s1.at("n_grains")},
               {"config_file", rec.config_file.empty() ? Json("(built-in default)") : Json(rec.config_file)},
               {"region_rule", chain.region_rule},
               {"region_m", app::region_json(region)},
               {"voxel_size_m", voxel_m},
               {"porosity_sediment", phi_sediment},
               {"porosity_compact", phi_compact},
               {"porosity_cement", s3.at("porosity_after")}};
  if (with_clay) summary["porosity_clay"] = last.at("porosity_after");
  summary["porosity_final"] = last.at("porosity_after");
  summary["target_porosity"] = d.target_porosity ? Json(*d.target_porosity) : Json(nullptr);
  summary["kappa"] = s3.at("kappa");
  summary["kappa_unit"] = s3.at("kappa_unit");
  summary["kappa_solved"] = s3.at("kappa_solved");
  summary["xi"] = s3.at("xi");
  summary["zeta"] = s3.at("zeta");
  summary["bulk_volume_reduction"] = s2.at("bulk_volume_reduction");
  summary["pack_surface_height_m"] = s1.at("pack_surface_height_m");
  summary["connected_porosity"] = last.at("connected_porosity");
  summary["specific_surface_per_m"] = last.at("specific_surface_per_m");
  summary["s2"] = last.value("s2", Json(nullptr));
  summary["cement_fraction"] = last.at("cement_fraction");
  summary["clay_fraction"] = last.at("clay_fraction");
  summary["stages"] = stages;
  summary["wall_seconds_stages"] = total;
  summary["wall_seconds_this_process"] = seconds;
  summary["final_image"] = std::string(with_clay ? kStages[3] : kStages[2]) + "/labels.tif";
  summary["test"] = chain.triaxial ? "triaxial" : "none";
  summary["flow"] = chain.flow;
  if (chain.flow) {
    summary["permeability_m2"] = s6.at("permeability_m2");
    summary["permeability_darcy"] = s6.at("permeability_darcy");
    summary["formation_factor"] = s6.at("formation_factor");
    summary["flow_converged"] = s6.at("converged");
  }
  if (chain.triaxial) {
    Json t{{"folder", kStages[4]}};
    for (const char* k : {"n_grains", "n_bonds", "bonds_per_grain", "youngs_modulus_pa", "poisson_ratio", "peak_stress_pa",
                          "peak_deviator_pa", "strain_at_peak", "peak_found", "broken_bonds_at_peak", "broken_fraction_at_peak",
                          "broken_fraction_final", "confining_stress_pa", "confining_stress_max_deviation",
                          "strain_rate_per_s", "steps", "wall_seconds"})
      if (s5.contains(k)) t[k] = s5.at(k);
    summary["triaxial"] = t;
  }
  return summary;
}

}  // namespace

namespace sedrock::app {

Json run_chain(const ChainRequest& r) {
  app::Stopwatch clock;
  const std::string record_path = r.out + "/run.json";
  ChainRun run(r, chain_record(r, record_path));
  if (!r.resume) check_chain_estimates(run.chain);
  if (r.dry_run) {
    app::check_output_path(r.out);  // an --out under a file is found now, not after the first stage
    run.print_plan();
    return Json::object();
  }
  app::make_output_dir(r.out, r.resume);
  if (!r.resume) dem::write_file_atomic(record_path, run.rec.to_json().dump(2) + "\n");
  run.dem_stages();
  run.check_stages_agree();
  run.image_stages();
  run.s3 = read_json(run.d3 + "/summary.json");
  if (run.chain.triaxial) run.triaxial_stage();
  if (run.chain.flow) run.flow_stage();
  const Json summary = run.summary_json(clock.seconds());
  app::write_summary(r.out, summary);
  std::cerr << "[reconstruct] porosity: sediment " << run.phi_sediment << ", compact " << run.phi_compact << ", cement "
            << run.s3.at("porosity_after").get<double>();
  if (run.with_clay) std::cerr << ", clay " << summary.at("porosity_clay").get<double>();
  std::cerr << " (final), kappa " << run.s3.at("kappa").get<double>() << "; outputs in " << r.out << "\n";
  return summary;
}

}  // namespace sedrock::app
