// The numeric checks every app's command line gets (cli_options.hpp).
#include "cli_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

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

}  // namespace sedrock::app
