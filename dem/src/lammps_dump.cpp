// LAMMPS text dump reader (lammps_dump.hpp).
#include "sedrock/dem/lammps_dump.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "csv_text.hpp"
#include "sedrock/dem/errors.hpp"

namespace sedrock::dem {

namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

struct Reader {
  std::string path;
  std::istream& in;
  long line_no = 0;
  std::string line;
  bool next() {
    if (!std::getline(in, line)) return false;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("LAMMPS dump '" + path + "' line " + std::to_string(line_no) + ": " + what);
  }
  double number(const std::string& s, const std::string& what) const {
    double v = 0;
    if (!csv_text::parse_number(s, v)) fail(what + " '" + s + "' is not a finite number");
    return v;
  }
  std::string need_line(const std::string& what) {
    if (!next()) fail("the file ends before " + what + " (a truncated dump)");
    return line;
  }
};

// Column indices of one ATOMS header.
struct Columns {
  int id = -1, radius = -1, diameter = -1;
  std::array<int, 3> pos{-1, -1, -1};
  std::array<bool, 3> scaled{};
  std::size_t count = 0;
};

Columns columns_of(const std::vector<std::string>& w, Reader& r) {
  Columns c;
  c.count = w.size() - 2;  // after "ITEM:" "ATOMS"
  const char* plain[3] = {"x", "y", "z"};
  const char* unwrapped[3] = {"xu", "yu", "zu"};
  const char* scaled[3] = {"xs", "ys", "zs"};
  for (std::size_t k = 2; k < w.size(); ++k) {
    const std::string& n = w[k];
    const int i = int(k - 2);
    if (n == "id") c.id = i;
    if (n == "radius") c.radius = i;
    if (n == "diameter") c.diameter = i;
    for (int a = 0; a < 3; ++a) {
      if (n == plain[a] || n == unwrapped[a]) c.pos[std::size_t(a)] = i;
      if (n == scaled[a] && c.pos[std::size_t(a)] < 0) {
        c.pos[std::size_t(a)] = i;
        c.scaled[std::size_t(a)] = true;
      }
    }
  }
  if (c.id < 0) r.fail("the ATOMS header has no 'id' column");
  for (int a = 0; a < 3; ++a)
    if (c.pos[std::size_t(a)] < 0)
      r.fail(std::string("the ATOMS header has no position column for ") + plain[a] + " (" + plain[a] + ", " +
             unwrapped[a] + " or " + scaled[a] + ")");
  if (c.radius < 0 && c.diameter < 0)
    r.fail("the ATOMS header has no 'radius' or 'diameter' column (dump custom ... radius)");
  return c;
}

LammpsDump read_dump_stream(std::istream& in, const std::string& path) {
  Reader r{path, in, 0, {}};
  LammpsDump last;
  bool any = false;
  while (r.next()) {
    if (csv_text::trim(r.line).empty()) continue;
    if (csv_text::trim(r.line) != "ITEM: TIMESTEP") r.fail("expected 'ITEM: TIMESTEP', found '" + r.line + "'");
    LammpsDump d;
    long long id = 0;
    const std::string ts = csv_text::trim(r.need_line("the timestep"));
    if (!csv_text::parse_id(ts, id)) r.fail("the timestep '" + ts + "' is not a whole number");
    d.timestep = id;
    if (csv_text::trim(r.need_line("ITEM: NUMBER OF ATOMS")) != "ITEM: NUMBER OF ATOMS")
      r.fail("expected 'ITEM: NUMBER OF ATOMS'");
    long long n = 0;
    const std::string ns = csv_text::trim(r.need_line("the number of atoms"));
    if (!csv_text::parse_id(ns, n)) r.fail("the number of atoms '" + ns + "' is not a whole number");
    const auto bw = words(r.need_line("ITEM: BOX BOUNDS"));
    if (bw.size() < 3 || bw[0] != "ITEM:" || bw[1] != "BOX" || bw[2] != "BOUNDS") r.fail("expected 'ITEM: BOX BOUNDS'");
    if (bw.size() >= 6 && (bw[3] == "xy" || bw[3] == "xz" || bw[3] == "yz"))
      r.fail("a triclinic box (" + bw[3] + " " + bw[4] + " " + bw[5] + ") has no sedrock pack");
    if (bw.size() != 6) r.fail("'ITEM: BOX BOUNDS' needs three boundary flags (e.g. 'pp pp ff')");
    for (int a = 0; a < 3; ++a) {
      d.boundary[std::size_t(a)] = bw[std::size_t(3 + a)];
      d.periodic[std::size_t(a)] = bw[std::size_t(3 + a)] == "pp";
      const auto lw = words(r.need_line("the box bounds"));
      if (lw.size() != 2) r.fail("a box-bounds line needs two numbers, lo and hi");
      d.bounds[std::size_t(2 * a)] = r.number(lw[0], "box bound");
      d.bounds[std::size_t(2 * a + 1)] = r.number(lw[1], "box bound");
      if (!(d.bounds[std::size_t(2 * a)] < d.bounds[std::size_t(2 * a + 1)])) r.fail("a box bound's lo is not below its hi");
    }
    const auto aw = words(r.need_line("ITEM: ATOMS"));
    if (aw.size() < 2 || aw[0] != "ITEM:" || aw[1] != "ATOMS") r.fail("expected 'ITEM: ATOMS <columns>'");
    const Columns c = columns_of(aw, r);
    d.pack.dimension = 3;
    d.pack.has_box = true;
    for (int a = 0; a < 3; ++a) {
      d.pack.box.lo[std::size_t(a)] = d.bounds[std::size_t(2 * a)];
      d.pack.box.hi[std::size_t(a)] = d.bounds[std::size_t(2 * a + 1)];
      d.pack.periodic[std::size_t(a)] = d.periodic[std::size_t(a)];
    }
    std::unordered_set<long long> seen;
    d.pack.grains.reserve(std::size_t(std::min<long long>(n, 1 << 20)));  // the count is the file's claim
    for (long long k = 0; k < n; ++k) {
      const auto f = words(r.need_line("atom " + std::to_string(k + 1) + " of " + std::to_string(n)));
      if (f.size() != c.count)
        r.fail("an atom row has " + std::to_string(f.size()) + " fields, the ATOMS header " + std::to_string(c.count));
      Grain g;
      long long gid = 0;
      if (!csv_text::parse_id(f[std::size_t(c.id)], gid)) r.fail("the id '" + f[std::size_t(c.id)] + "' is not a whole number");
      if (!seen.insert(gid).second) r.fail("atom id " + std::to_string(gid) + " appears twice");
      g.id = gid;
      double x[3];
      for (int a = 0; a < 3; ++a) {
        x[a] = r.number(f[std::size_t(c.pos[std::size_t(a)])], "position");
        if (c.scaled[std::size_t(a)])
          x[a] = d.bounds[std::size_t(2 * a)] + x[a] * (d.bounds[std::size_t(2 * a + 1)] - d.bounds[std::size_t(2 * a)]);
      }
      g.x = x[0];
      g.y = x[1];
      g.z = x[2];
      g.r = c.radius >= 0 ? r.number(f[std::size_t(c.radius)], "radius") : 0.5 * r.number(f[std::size_t(c.diameter)], "diameter");
      if (!(g.r > 0)) r.fail("atom " + std::to_string(gid) + " has a radius that is not positive");
      d.pack.grains.push_back(g);
    }
    last = std::move(d);
    any = true;
  }
  if (!any) throw InputError("LAMMPS dump '" + path + "' holds no snapshot ('ITEM: TIMESTEP')");
  return last;
}

}  // namespace

LammpsDump parse_lammps_dump(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  return read_dump_stream(in, source);
}

LammpsDump read_lammps_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open LAMMPS dump '" + path + "'");
  return read_dump_stream(in, path);
}

}  // namespace sedrock::dem
