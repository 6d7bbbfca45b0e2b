// Config files for the apps (TOML): typed lookups by dotted key with defaults, every key that is
// read is remembered, and keys nobody read are rejected ("unknown config key 'settle.critrion'").
#pragma once
#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace sedrock::app {

class Config {
 public:
  Config() = default;
  /// @brief Parse a TOML file. Throws dem::InputError with the file, line and message on error.
  static Config load(const std::string& path);
  static Config parse(const std::string& text, const std::string& source);
  /// @brief A config from a table built in memory (the Python module's config dicts); `source`
  /// names it in errors.
  static Config from_table(toml::table table, const std::string& source);

  double number(const std::string& key, double fallback);
  long integer(const std::string& key, long fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback);
  bool has(const std::string& key) const;
  /// @brief The key is present and holds a string (for keys that take a number or a word).
  bool is_string(const std::string& key) const;

  /// Throw InputError naming the first key in the file that no lookup asked for.
  void reject_unknown() const;
  std::string source() const { return source_; }

 private:
  const toml::node* find(const std::string& key) const;
  toml::table table_;
  std::string source_ = "(defaults)";
  std::set<std::string> used_;
};

/// "x0,x1,y0,y1,z0,z1" (metres) into six numbers; throws InputError naming `field`.
std::array<double, 6> parse_region(const std::string& text, const std::string& field);

/// Every app takes a thread count in 1..kMaxThreads: N means N threads (more than the machine's
/// cores is allowed, and slower); zero, negative or larger counts are errors.
constexpr int kMaxThreads = 256;
/// Throws InputError naming `field` unless 1 <= n <= kMaxThreads.
void check_threads(long long n, const std::string& field);

/// Throws InputError unless 0 <= s <= 1e9 and finite ('output.checkpoint_every_wall_s').
void check_checkpoint_wall_s(double s);

/// @brief A command-line value over its config key: `value` if `flag` ("--seed") is among the
/// flags `given`, else `otherwise` (the config's). Both are evaluated: every key is read and checked.
template <class T>
T given_or(const std::set<std::string>& given, const char* flag, const T& value, const T& otherwise) {
  return given.count(flag) > 0 ? value : otherwise;
}

/// Parse a whole number; throws InputError naming `field` ("1.5abc" is rejected).
double parse_number(const std::string& text, const std::string& field);

}  // namespace sedrock::app
