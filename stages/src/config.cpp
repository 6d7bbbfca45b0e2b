// TOML config lookups with unknown-key rejection.
#include "sedrock/stages/config.hpp"

#include <cerrno>
#include <fstream>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "sedrock/dem/errors.hpp"

namespace sedrock::app {

using dem::InputError;

Config Config::parse(const std::string& text, const std::string& source) {
  Config c;
  c.source_ = source;
  try {
    c.table_ = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << " line " << e.source().begin.line << ": " << e.description();
    throw InputError(s.str());
  }
  return c;
}

Config Config::from_table(toml::table table, const std::string& source) {
  Config c;
  c.source_ = source;
  c.table_ = std::move(table);
  return c;
}

Config Config::load(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError("cannot open config file '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse(ss.str(), path);
}

const toml::node* Config::find(const std::string& key) const {
  return table_.at_path(key).node();
}

bool Config::has(const std::string& key) const { return find(key) != nullptr; }

bool Config::is_string(const std::string& key) const {
  const toml::node* n = find(key);
  return n != nullptr && n->is_string();
}

namespace {
[[noreturn]] void bad(const std::string& src, const std::string& key, const std::string& what) {
  throw InputError(src + ": config key '" + key + "' " + what);
}
}  // namespace

double Config::number(const std::string& key, double fallback) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) return fallback;
  double v;
  if (auto d = n->value_exact<double>()) v = *d;
  else if (auto i = n->value_exact<int64_t>()) v = double(*i);
  else bad(source_, key, "must be a number");
  if (!std::isfinite(v)) bad(source_, key, "must be finite");
  return v;
}

long Config::integer(const std::string& key, long fallback) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (auto i = n->value_exact<int64_t>()) return long(*i);
  if (auto d = n->value_exact<double>())
    if (std::isfinite(*d) && *d == std::floor(*d) && std::abs(*d) < 9e15) return long(*d);
  bad(source_, key, "must be an integer");
}

bool Config::boolean(const std::string& key, bool fallback) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (auto b = n->value_exact<bool>()) return *b;
  bad(source_, key, "must be true or false");
}

std::string Config::string(const std::string& key, const std::string& fallback) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (auto s = n->value_exact<std::string>()) return *s;
  bad(source_, key, "must be a string");
}

std::vector<double> Config::numbers(const std::string& key, const std::vector<double>& fallback) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) return fallback;
  const toml::array* a = n->as_array();
  if (!a) bad(source_, key, "must be an array of numbers");
  std::vector<double> out;
  for (const auto& e : *a) {
    if (auto d = e.value_exact<double>()) out.push_back(*d);
    else if (auto i = e.value_exact<int64_t>()) out.push_back(double(*i));
    else bad(source_, key, "must be an array of numbers");
    if (!std::isfinite(out.back())) bad(source_, key, "must hold finite numbers");
  }
  return out;
}

void Config::reject_unknown() const {
  // Walk every leaf key of the file; tables are containers, not keys.
  std::vector<std::pair<std::string, const toml::table*>> stack{{"", &table_}};
  while (!stack.empty()) {
    auto [prefix, t] = stack.back();
    stack.pop_back();
    for (const auto& [k, v] : *t) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (const toml::table* sub = v.as_table()) {
        stack.emplace_back(key, sub);
        continue;
      }
      if (!used_.count(key)) {
        std::ostringstream s;
        s << source_;
        if (v.source().begin.line > 0) s << " line " << v.source().begin.line;  // none for a table built in memory
        s << ": unknown config key '" << key << "'";
        throw InputError(s.str());
      }
    }
  }
}

double parse_number(const std::string& text, const std::string& field) {
  const char* b = text.c_str();
  char* e = nullptr;
  errno = 0;
  const double v = std::strtod(b, &e);
  if (text.empty() || e == b || *e != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError("'" + field + "': '" + text + "' is not a finite number");
  return v;
}

std::array<double, 6> parse_region(const std::string& text, const std::string& field) {
  std::array<double, 6> r{};
  std::stringstream ss(text);
  std::string tok;
  int k = 0;
  while (std::getline(ss, tok, ',')) {
    if (k >= 6) throw InputError("'" + field + "' needs six numbers x0,x1,y0,y1,z0,z1 (m)");
    r[std::size_t(k++)] = parse_number(tok, field);
  }
  if (k != 6) throw InputError("'" + field + "' needs six numbers x0,x1,y0,y1,z0,z1 (m)");
  for (int a = 0; a < 3; ++a)
    if (!(r[std::size_t(2 * a + 1)] > r[std::size_t(2 * a)]))
      throw InputError("'" + field + "': upper bound must exceed lower bound on every axis");
  return r;
}

void check_threads(long long n, const std::string& field) {
  if (n < 1 || n > kMaxThreads)
    throw dem::InputError("'" + field + "' must be a whole number of threads in 1.." + std::to_string(kMaxThreads) +
                          ", got " + std::to_string(n));
}

void check_checkpoint_wall_s(double s) {
  if (!(s >= 0 && s <= 1e9))
    throw dem::InputError("'output.checkpoint_every_wall_s' must be a number of seconds in [0, 1e9] (0: off), got " +
                          std::to_string(s));
}

}  // namespace sedrock::app
