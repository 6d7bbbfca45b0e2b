// Small text helpers shared by the CSV readers of the DEM library (pack_io.cpp, crack_io.cpp):
// trimming, lower-casing, splitting on commas, strict number parsing. Internal: not installed.
#pragma once
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace sedrock::dem::csv_text {

inline std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

inline std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

/// A whole finite number: "1.5abc", "", "nan", "inf" and overflow ("1e400") are rejected; an
/// underflow ("1e-320") is the tiny or zero value strtod gives.
inline bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  v = std::strtod(b, &e);
  if (e == b || *e != '\0') return false;
  if (errno == ERANGE && std::abs(v) > 1.0) return false;  // overflow (HUGE_VAL)
  return std::isfinite(v);
}

/// A whole non-negative integer that fits in int64 ("12", not "1.5", "1e19", "-3" or "9223372036854775808").
inline bool parse_id(const std::string& s, long long& v) {
  if (s.empty() || s[0] == '-' || s[0] == '+') return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  errno = 0;
  char* e = nullptr;
  v = std::strtoll(s.c_str(), &e, 10);
  return errno != ERANGE && *e == '\0';
}

/// @brief The six numbers after "# box" (x0 x1 y0 y1 z0 z1, m) from `rest`, into lo/hi. Returns an
/// empty string, or what is wrong ("needs six numbers", "more than six", "upper bound below lower").
template <class Array3>
std::string parse_box_numbers(const std::string& rest, Array3& lo, Array3& hi) {
  std::istringstream hs(rest);
  double v[6];
  std::string tok;
  for (int k = 0; k < 6; ++k)
    if (!(hs >> tok) || !parse_number(tok, v[k])) return "'# box' needs six numbers x0 x1 y0 y1 z0 z1";
  if (hs >> tok) return "'# box' has more than six numbers";
  for (int a = 0; a < 3; ++a) {
    if (!(v[2 * a + 1] >= v[2 * a])) return "'# box' has upper bound below lower bound";
    lo[a] = v[2 * a];
    hi[a] = v[2 * a + 1];
  }
  return {};
}

}  // namespace sedrock::dem::csv_text
