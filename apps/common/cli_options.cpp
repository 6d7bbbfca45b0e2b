// The options several apps share, and the numeric checks every app's command line gets
// (cli_options.hpp).
#include "cli_options.hpp"

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <cstdlib>
#include <limits>
#include <string>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {
namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

/// A FLOAT value: whatever CLI11 would read must be finite.
std::string finite_number(std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() && *end == '\0' && !std::isfinite(v))
    return "value " + s + " is not a finite number";
  return {};  // anything else is left to CLI11's own conversion and validators
}

/// An INT value: decimal digits with an optional sign, within int64 (and >= 0 for UINT); leading
/// zeros are stripped so that CLI11's base-0 reading sees the decimal value.
std::string decimal_integer(std::string& s, bool is_unsigned) {
  std::size_t i = 0;
  const bool neg = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) i = 1;
  if (i == s.size()) return "value '" + s + "' is not a whole number";
  for (std::size_t k = i; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') {
      // A number CLI11 would read otherwise (1e3, 0x10, 2.5) or refuse: say what is expected.
      return "value '" + s + "' is not a whole number in decimal digits";
    }
  std::size_t first = i;
  while (first + 1 < s.size() && s[first] == '0') ++first;
  const std::string digits = s.substr(first);
  errno = 0;
  char* end = nullptr;
  (void)std::strtoll((neg ? "-" + digits : digits).c_str(), &end, 10);
  if (errno == ERANGE)
    return "value " + s + " is out of range (whole numbers up to " +
           std::to_string(std::numeric_limits<long long>::max()) + ")";
  if (is_unsigned && neg && digits != "0") return "value " + s + " must not be negative";
  s = (neg ? "-" : "") + digits;
  return {};
}

}  // namespace

void check_numbers(CLI::App& cli) {
  for (CLI::Option* o : cli.get_options()) {
    const std::string type = o->get_type_name();
    if (starts_with(type, "FLOAT")) {
      // transform puts the check first, so that `inf` is named as such, not as out of range.
      o->transform(CLI::Validator(finite_number, "", "finite"));
    } else if (starts_with(type, "INT") || starts_with(type, "UINT")) {
      const bool u = starts_with(type, "UINT");
      // transform, not check: it rewrites the string (leading zeros) before the range validators.
      o->transform(CLI::Validator([u](std::string& s) { return decimal_integer(s, u); }, "", "decimal"));
    }
  }
}

std::optional<int> parse_command_line(CLI::App& cli, int argc, char** argv) {
  check_numbers(cli);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  return std::nullopt;
}

CLI::Option* add_out_option(CLI::App& cli, std::string& out, bool required) {
  CLI::Option* o = cli.add_option("--out", out, "output folder (the run's own: docs/file-formats.md)");
  if (required) o->required();
  return o;
}

CLI::Option* add_config_option(CLI::App& cli, std::string& path, const std::string& default_text) {
  return cli
      .add_option("--config", path,
                  "TOML config (keys: docs/config-reference.md; unknown keys are errors; an option given wins over its key)" +
                      (default_text.empty() ? std::string() : "; without it: " + default_text))
      ->check(CLI::ExistingFile);
}

CLI::Option* add_force_option(CLI::App& cli, bool& force) {
  return cli.add_flag("--force", force,
                      "run although a numerical-safety check fails (a time step above the contact law's stable step; a "
                      "compression test's loading under 20 wave transits); never skips an input check");
}

std::string ResumeRequest::path(const std::string& out) const {
  if (!given) return {};
  if (!checkpoint.empty()) return checkpoint;
  const std::string own = (out.empty() ? std::string(".") : out) + "/checkpoint.bin";
  if (!std::filesystem::is_regular_file(own))
    throw dem::InputError("'--resume': no checkpoint '" + own + "' in --out (name one: --resume CHECKPOINT)");
  return own;
}

CLI::Option* add_resume_option(CLI::App& cli, ResumeRequest& resume, ResumeForm form) {
  if (form == ResumeForm::OwnFolder)
    return cli.add_flag_callback(
        "--resume", [&resume] { resume.given = true; }, "continue the interrupted run in --out from its checkpoint");
  CLI::Option* o = cli.add_option_function<std::string>(
      "--resume",
      [&resume](const std::string& path) {
        resume.given = true;
        resume.checkpoint = path;
      },
      "continue from a checkpoint: the one named, else --out's own checkpoint.bin");
  o->expected(0, 1);
  o->check(CLI::Validator(
      [](std::string& path) { return path.empty() ? std::string() : CLI::ExistingFile(path); }, "[CHECKPOINT]"));
  return o;
}

}  // namespace sedrock::app
