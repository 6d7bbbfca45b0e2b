// sedrock.run(stage, config, out, threads, progress): a stage of the apps, run from Python with
// the apps' own code (sedrock::stages' runners and config readers), its config a dict with the
// keys of the TOML configs (docs/config-reference.md; nested dicts for sections). The GIL is
// released while the stage runs; the progress reports of the DEM stages call back into Python,
// where Ctrl-C (and an exception in the callback) stops the run.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "sedrock/stages/config.hpp"
#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/compression_run.hpp"
#include "sedrock/stages/run_cracks.hpp"
#include "sedrock/stages/calibration.hpp"
#include "sedrock/stages/chain.hpp"
#include "sedrock/stages/diagenesis_options.hpp"
#include "sedrock/stages/flow_options.hpp"
#include "sedrock/stages/output_folder.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/stages/stage_compact.hpp"
#include "sedrock/stages/stage_diagenesis.hpp"
#include "sedrock/stages/stage_flow.hpp"
#include "sedrock/stages/stage_sediment.hpp"
#include "sedrock/stages/summary.hpp"

namespace py = pybind11;

namespace sedrock::python {

namespace {

/// Thrown by the progress sink to unwind a run; the Python error it stands for is pending.
struct Stopped : std::exception {};

/// A config dict to a TOML table: dicts are tables, bool/int/float/str values, lists arrays.
/// Sections nest at most kMaxDepth deep (the configs use two levels).
constexpr int kMaxDepth = 16;
toml::table table_of(const py::dict& d, const std::string& where, int depth = 0);

toml::array array_of(const py::handle& seq, const std::string& key) {
  toml::array a;
  for (const py::handle item : seq) {
    if (py::isinstance<py::bool_>(item)) a.push_back(item.cast<bool>());
    else if (py::isinstance<py::int_>(item)) {
      try {
        a.push_back(item.cast<std::int64_t>());
      } catch (const py::cast_error&) {
        throw dem::InputError("config key '" + key + "': an integer in the list does not fit in 64 bits");
      }
    }
    else if (py::isinstance<py::float_>(item)) a.push_back(item.cast<double>());
    else if (py::isinstance<py::str>(item)) a.push_back(item.cast<std::string>());
    else throw dem::InputError("config key '" + key + "': a list holds numbers, booleans or strings only");
  }
  return a;
}

toml::table table_of(const py::dict& d, const std::string& where, int depth) {
  if (depth > kMaxDepth)
    throw dem::InputError("config key '" + where + "': sections nest more than " + std::to_string(kMaxDepth) + " deep");
  toml::table t;
  for (const auto& [k, v] : d) {
    if (!py::isinstance<py::str>(k)) throw dem::InputError("config: every key must be a string (in '" + where + "')");
    const std::string key = k.cast<std::string>();
    const std::string path = where.empty() ? key : where + "." + key;
    if (key.empty() || key.find('.') != std::string::npos)
      throw dem::InputError("config key '" + path + "': nest sections as dicts, not dotted names");
    if (py::isinstance<py::dict>(v)) t.insert(key, table_of(v.cast<py::dict>(), path, depth + 1));
    else if (py::isinstance<py::bool_>(v)) t.insert(key, v.cast<bool>());
    else if (py::isinstance<py::int_>(v)) {
      try {
        t.insert(key, v.cast<std::int64_t>());
      } catch (const py::cast_error&) {
        throw dem::InputError("config key '" + path + "': the integer does not fit in 64 bits");
      }
    } else if (py::isinstance<py::float_>(v)) t.insert(key, v.cast<double>());
    else if (py::isinstance<py::str>(v)) t.insert(key, v.cast<std::string>());
    else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) t.insert(key, array_of(v, path));
    else throw dem::InputError("config key '" + path + "': " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                               " is not a config value (a number, boolean, string, list or dict)");
  }
  return t;
}

/// The stage's app name: the writer its output folder's manifest records, as the app's would.
const char* app_of(const std::string& stage) {
  if (stage == "sediment") return "sedrock-sediment";
  if (stage == "compact") return "sedrock-compact";
  if (stage == "diagenesis") return "sedrock-diagenesis";
  if (stage == "flow") return "sedrock-flow";
  if (stage == "biaxial") return "sedrock-biaxial";
  if (stage == "cracks") return "sedrock-cracks";
  if (stage == "calibrate") return "sedrock-calibrate";
  if (stage == "reconstruct") return "sedrock-reconstruct";
  throw dem::InputError("'stage': '" + stage +
                        "' is not a stage this module runs (sediment, compact, diagenesis, flow, biaxial, cracks, "
                        "calibrate, reconstruct)");
}

/// The compression test's flags from run()'s arguments: only `threads` stands for a flag.
app::BiaxialFlags biaxial_flags(std::optional<int> threads) {
  app::BiaxialFlags f;
  if (threads) {
    f.threads = *threads;
    f.given.insert("--threads");
  }
  return f;
}

/// Read the stage's config (every key checked, unknown keys refused) and run it into `out`.
app::Json run_stage(const std::string& stage, app::Config& cfg, const std::string& out, std::optional<int> threads,
                    const toml::table& table) {
  if (threads) app::check_threads(*threads, "threads");
  if (stage == "reconstruct") {  // the chain reads its config as TOML text (run.json keeps it)
    app::ChainRequest r;
    r.out = out;
    r.config_path = "(config dict)";
    std::ostringstream text;
    text << table << "\n";
    r.config_text = text.str();
    if (r.config_text.find_first_not_of(" \n") == std::string::npos) r.config_text = "# (an empty config dict)\n";
    if (threads) {
      r.threads = *threads;
      r.given.insert("--threads");
    }
    return app::run_chain(r);
  }
  if (stage == "sediment") {
    app::SedimentOverrides o;
    if (threads) o.threads = *threads;
    const app::SedimentPlan plan = app::read_sediment_plan(cfg, o);
    cfg.reject_unknown();
    return app::run_sediment(plan, out, "");
  }
  if (stage == "compact") {
    const std::string pack = cfg.string("compact.pack", "");
    if (pack.empty()) throw dem::InputError("'compact.pack' is required: the settled pack to compact");
    app::CompactOverrides o;
    if (threads) o.threads = *threads;
    const app::CompactPlan plan = app::read_compact_plan(cfg, o);
    cfg.reject_unknown();
    return app::run_compact(plan, pack, out, "");
  }
  if (stage == "diagenesis") {
    app::DiagenesisOptions o;
    if (cfg.has("out")) throw dem::InputError("config key 'out': give the output folder as run()'s 'out'");
    app::read_diagenesis_config(cfg, "", true, o);
    cfg.reject_unknown();
    o.out = out;
    if (threads) o.threads = *threads;
    app::check_diagenesis_options(o);
    return app::run_diagenesis(o);
  }
  if (stage == "biaxial") {  // the config's 'dimension' picks the biaxial (2) or triaxial (3) test
    app::RunSpec spec;
    spec.out = out;
    app::BiaxialFlags f = biaxial_flags(threads);
    app::read_run_spec_config(cfg, f, spec);
    return app::run_compression(spec);
  }
  if (stage == "calibrate") {  // the [calibrate] targets, then the compression test's keys
    app::CalibrationTargets t;
    app::read_calibration_config(cfg, t);
    app::check_calibration_targets(t);
    app::BiaxialFlags f = biaxial_flags(threads);
    if (!cfg.has("specimen.scale")) {  // the app's default: a fifth of the paper's specimen
      f.scale = 0.2;
      f.given.insert("--scale");
    }
    app::RunSpec base;
    base.out = out + "/eval";
    app::read_run_spec_config(cfg, f, base);
    return app::run_calibration(base, t, out);
  }
  if (stage == "cracks") {  // no threads: the box counting is serial
    if (cfg.has("out")) throw dem::InputError("config key 'out': give the output folder as run()'s 'out'");
    cracks::CracksOptions o;
    cracks::read_cracks_config(cfg, {}, o);
    o.out = out;
    return cracks::run_cracks(o);
  }
  app::FlowOptions o;  // "flow"
  if (cfg.has("flow.out")) throw dem::InputError("config key 'flow.out': give the output folder as run()'s 'out'");
  app::read_flow_config(cfg, true, o);
  cfg.reject_unknown();
  o.out = out;
  if (threads) o.threads = *threads;
  app::check_flow_options(o);
  return app::run_flow(o);
}

py::object run(const std::string& stage, const py::dict& config, const std::string& out, std::optional<int> threads,
               const py::object& progress) {
  const char* app_name = app_of(stage);
  if (out.empty()) throw dem::InputError("'out' must not be empty");
  const toml::table table = table_of(config, "");
  app::Config cfg = app::Config::from_table(table, "(config dict)");
  // Every report checks for Ctrl-C and calls `progress` (step, figure of merit, seconds left or None).
  app::set_progress_sink([&progress](const app::ProgressReport& r) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw Stopped{};
    if (!progress.is_none()) {
      try {
        progress(r.step, r.figure, r.eta_s >= 0 ? py::object(py::float_(r.eta_s)) : py::object(py::none()));
      } catch (py::error_already_set& e) {
        e.restore();
        throw Stopped{};
      }
    }
  });
  app::set_output_app_name(app_name);
  app::Json summary;
  bool stopped = false;
  {
    py::gil_scoped_release release;
    try {
      summary = run_stage(stage, cfg, out, threads, table);
    } catch (const Stopped&) {
      stopped = true;
    } catch (...) {
      app::set_progress_sink({});
      app::release_output_folders();
      throw;
    }
    app::set_progress_sink({});
    app::release_output_folders();
  }
  if (stopped) throw py::error_already_set();  // the KeyboardInterrupt or the callback's exception
  return py::module_::import("json").attr("loads")(summary.dump());
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run", &run, py::arg("stage"), py::arg("config"), py::arg("out"), py::arg("threads"), py::arg("progress"));
}

}  // namespace sedrock::python
