// Pack CSV reading and writing (format: docs/file-formats.md).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "sedrock/dem/atomic_file.hpp"
#include "csv_text.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack.hpp"

namespace sedrock::dem {
namespace {

using csv_text::lower;
using csv_text::parse_id;
using csv_text::parse_number;
using csv_text::split_commas;
using csv_text::trim;

std::string where(const std::string& source, size_t line) {
  return source + " line " + std::to_string(line) + ": ";
}

/// Where grain `i` of a pack came from: its line in a file, or (no lines: a pack built in memory)
/// its position in the pack.
std::string where_grain(const std::string& source, const std::vector<long>& lines, std::size_t i) {
  return lines.empty() ? source + ": [" + std::to_string(i) + "] " : where(source, std::size_t(lines[i]));
}

}  // namespace

Box grain_bounds(const Pack& pack) {
  Box b;
  if (pack.grains.empty()) return b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::numeric_limits<double>::infinity();
    b.hi[a] = -std::numeric_limits<double>::infinity();
  }
  for (const auto& g : pack.grains) {
    const double c[3] = {g.x, g.y, g.z};
    for (int a = 0; a < 3; ++a) {
      const double rr = (pack.dimension == 2 && a == 2) ? 0.0 : g.r;
      b.lo[a] = std::min(b.lo[a], c[a] - rr);
      b.hi[a] = std::max(b.hi[a], c[a] + rr);
    }
  }
  return b;
}

namespace {

/// What a pack file must not contradict in itself: ids are unique, and every centre lies in the
/// `# box` it declares: on a walled axis in [x0, x1] (a grain may reach past a wall, its centre
/// may not), on a periodic axis in [x0, x1), both to within 1e-9 of the extent (the rounding of a
/// written centre). Errors name the file, the line (or, with no `lines`, the grain's index) and the grain.
void check_consistency(const Pack& pack, const std::vector<long>& lines, const std::string& source) {
  std::vector<std::size_t> order(pack.grains.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pack.grains[a].id != pack.grains[b].id ? pack.grains[a].id < pack.grains[b].id : a < b;
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (pack.grains[order[k]].id == pack.grains[order[k - 1]].id)
      throw InputError(where_grain(source, lines, order[k]) + "column 'id': grain id " + std::to_string(pack.grains[order[k]].id) +
                       (lines.empty() ? " repeats the id of grain [" + std::to_string(order[k - 1]) + "]"
                                      : " repeats the id of line " + std::to_string(lines[order[k - 1]])) +
                       " (ids must be unique)");
  if (!pack.has_box) return;
  static const char* names[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < pack.grains.size(); ++i) {
    const Grain& g = pack.grains[i];
    const double c[3] = {g.x, g.y, g.z};
    for (int a = 0; a < pack.dimension; ++a) {
      const double lo = pack.box.lo[std::size_t(a)], hi = pack.box.hi[std::size_t(a)];
      const double slack = 1e-9 * std::max(hi - lo, std::abs(lo) + std::abs(hi));
      const bool per = pack.periodic[std::size_t(a)];
      const bool inside = per ? (c[a] >= lo - slack && c[a] < hi + slack) : (c[a] >= lo - slack && c[a] <= hi + slack);
      if (!inside) {
        std::ostringstream m;
        m << std::setprecision(10) << "grain " << g.id << ": centre " << names[a] << " = " << c[a] << " m lies outside the '# box' ("
          << lo << " .. " << hi << " m along " << names[a] << (per ? ", a periodic axis: centres lie in [x0, x1)" : ", a walled axis")
          << ")";
        throw InputError(where_grain(source, lines, i) + m.str());
      }
    }
  }
}

}  // namespace

Pack parse_pack_csv(const std::string& text, const std::string& source) {
  if (text.find('\0') != std::string::npos)
    throw InputError(source + ": binary data (NUL byte) in a pack CSV file");
  Pack pack;
  std::istringstream in(text);
  std::string raw;
  size_t lineno = 0;
  int ix = -1, iy = -1, iz = -1, ir = -1, iid = -1;
  size_t ncols = 0;
  std::vector<long> grain_lines;  // the file line of each grain, for the consistency errors
  bool header = false;
  bool any_z = false;
  while (std::getline(in, raw)) {
    ++lineno;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::istringstream hs(line.substr(1));
      std::string key;
      hs >> key;
      if (key == "box") {
        if (pack.has_box) throw InputError(where(source, lineno) + "a second '# box' line (one box per pack)");
        std::string rest;
        std::getline(hs, rest);
        const std::string err = csv_text::parse_box_numbers(rest, pack.box.lo, pack.box.hi);
        if (!err.empty()) throw InputError(where(source, lineno) + err);
        pack.has_box = true;
      } else if (key == "seed") {
        std::string tok;
        long long v = 0;
        if (!(hs >> tok) || !parse_id(tok, v))  // 3e96 once overflowed the conversion (found by fuzz_pack_csv)
          throw InputError(where(source, lineno) + "'# seed' needs a whole number in 0.." +
                           std::to_string(std::numeric_limits<std::int64_t>::max()));
        pack.seed = std::int64_t(v);
      } else if (key == "periodic") {
        std::string axis;
        int count = 0;
        while (hs >> axis) {
          const int a = axis == "x" ? 0 : axis == "y" ? 1 : axis == "z" ? 2 : -1;
          if (a < 0 || pack.periodic[std::size_t(a)])
            throw InputError(where(source, lineno) + "'# periodic' takes distinct axes x, y, z; got '" + axis + "'");
          pack.periodic[std::size_t(a)] = true;
          ++count;
        }
        if (count == 0) throw InputError(where(source, lineno) + "'# periodic' names no axis");
      }
      continue;
    }
    const auto cells = split_commas(line);
    if (!header) {
      ncols = cells.size();
      for (size_t c = 0; c < cells.size(); ++c) {
        const std::string name = lower(cells[c]);
        if (name == "x") ix = int(c);
        else if (name == "y") iy = int(c);
        else if (name == "z") iz = int(c);
        else if (name == "r" || name == "radius") ir = int(c);
        else if (name == "id") iid = int(c);
      }
      if (ix < 0 || iy < 0 || ir < 0)
        throw InputError(where(source, lineno) +
                         "header must name columns x, y and r (or radius); got '" + line + "'");
      header = true;
      continue;
    }
    if (cells.size() != ncols)
      throw InputError(where(source, lineno) + "expected " + std::to_string(ncols) +
                       " columns, found " + std::to_string(cells.size()) +
                       " (truncated or malformed row)");
    Grain g;
    auto get = [&](int col, const char* name, double& v) {
      if (!parse_number(cells[size_t(col)], v))
        throw InputError(where(source, lineno) + "column '" + name + "': '" + cells[size_t(col)] +
                         "' is not a finite number");
    };
    get(ix, "x", g.x);
    get(iy, "y", g.y);
    if (iz >= 0) get(iz, "z", g.z);
    get(ir, "r", g.r);
    if (iid >= 0) {
      long long idv = 0;
      if (!parse_id(cells[size_t(iid)], idv))
        throw InputError(where(source, lineno) + "column 'id': '" + cells[size_t(iid)] +
                         "' is not a whole number in 0.." + std::to_string(std::numeric_limits<std::int64_t>::max()));
      g.id = static_cast<std::int64_t>(idv);
    } else {
      g.id = static_cast<std::int64_t>(pack.grains.size());
    }
    if (!(g.r > 0))
      throw InputError(where(source, lineno) + "column 'r': radius " + cells[size_t(ir)] +
                       " is not positive");
    if (g.z != 0.0) any_z = true;
    pack.grains.push_back(g);
    grain_lines.push_back(lineno);
  }
  if (!header) throw InputError(source + ": no header line (empty or comment-only file)");
  if (pack.grains.empty()) throw InputError(source + ": no grains after the header");
  pack.dimension = (iz >= 0 && any_z) ? 3 : 2;
  if ((pack.periodic[0] || pack.periodic[1] || pack.periodic[2]) && !pack.has_box)
    throw InputError("pack '" + source + "': '# periodic' needs a '# box' line (the box is the period)");
  if (pack.periodic[2] && pack.dimension == 2) throw InputError("pack '" + source + "': a 2D pack has no periodic z");
  if (!pack.has_box) pack.box = grain_bounds(pack);
  validate_pack(pack, source);
  check_consistency(pack, grain_lines, source);
  return pack;
}

void validate_pack(const Pack& pack, const std::string& source) {
  const int nd = pack.dimension;
  for (size_t i = 0; i < pack.grains.size(); ++i) {
    const auto& g = pack.grains[i];
    const std::string who = source + ": grain " + std::to_string(g.id) + ": ";
    if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.z))
      throw InputError(who + "centre is not finite");
    if (!std::isfinite(g.r) || !(g.r > 0)) throw InputError(who + "radius 'r' must be finite and positive");
    for (int a = 0; a < nd; ++a) {
      if (pack.box.extent(a) > 0 && 2.0 * g.r >= pack.box.extent(a))
        throw InputError(who + "radius 'r' = " + std::to_string(g.r) +
                         " m is as large as the box (diameter >= box extent along axis " +
                         std::to_string(a) + ")");
    }
  }
}

void check_pack(const Pack& pack, const std::string& source) {
  if (pack.dimension != 2 && pack.dimension != 3)
    throw InputError(source + ": 'dimension' must be 2 or 3, got " + std::to_string(pack.dimension));
  if ((pack.periodic[0] || pack.periodic[1] || pack.periodic[2]) && !pack.has_box)
    throw InputError(source + ": a periodic axis needs a box (the box is the period)");
  if (pack.periodic[2] && pack.dimension == 2) throw InputError(source + ": a 2D pack has no periodic z");
  if (pack.has_box)
    for (int a = 0; a < pack.dimension; ++a)
      if (!std::isfinite(pack.box.lo[std::size_t(a)]) || !std::isfinite(pack.box.hi[std::size_t(a)]) ||
          !(pack.box.hi[std::size_t(a)] > pack.box.lo[std::size_t(a)]))
        throw InputError(source + ": 'box' must be finite with x1 > x0 along each axis of the pack");
  for (std::size_t i = 0; i < pack.grains.size(); ++i)
    if (pack.dimension == 2 && pack.grains[i].z != 0)
      throw InputError(source + ": grain [" + std::to_string(i) + "]: a 2D pack has z = 0");
  validate_pack(pack, source);
  check_consistency(pack, {}, source);
}

Pack read_pack_csv(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("pack file '" + path + "' is a directory, not a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot open pack file '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_pack_csv(ss.str(), path);
}

void write_pack_csv(const std::string& path, const Pack& pack, const std::string& comment) {
  std::ostringstream o;
  o << "# sedrock pack v1 (SI units: metres)\n";
  if (!comment.empty()) {
    std::istringstream cs(comment);
    std::string l;
    while (std::getline(cs, l)) o << "# " << l << "\n";
  }
  if (pack.seed >= 0) o << "# seed " << pack.seed << "\n";
  o << std::setprecision(17);
  o << "# box " << pack.box.lo[0] << ' ' << pack.box.hi[0] << ' ' << pack.box.lo[1] << ' '
    << pack.box.hi[1] << ' ' << pack.box.lo[2] << ' ' << pack.box.hi[2] << "\n";
  if (pack.periodic[0] || pack.periodic[1] || pack.periodic[2]) {
    o << "# periodic";
    for (int a = 0; a < 3; ++a)
      if (pack.periodic[std::size_t(a)]) o << ' ' << "xyz"[a];
    o << "\n";
  }
  o << (pack.dimension == 2 ? "id,x,y,r\n" : "id,x,y,z,r\n");
  for (const auto& g : pack.grains) {
    o << g.id << ',' << g.x << ',' << g.y << ',';
    if (pack.dimension == 3) o << g.z << ',';
    o << g.r << '\n';
  }
  write_file_atomic(path, o.str());
}

}  // namespace sedrock::dem
