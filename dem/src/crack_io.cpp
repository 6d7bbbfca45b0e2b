// cracks.csv and stress_strain.csv reading and writing (format: docs/file-formats.md). The
// parsing rules follow pack_io.cpp: columns by name, '#' comments, CRLF, numbers parsed whole.
#include "sedrock/dem/crack_io.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "sedrock/dem/atomic_file.hpp"
#include "csv_text.hpp"
#include "sedrock/dem/errors.hpp"

namespace sedrock::dem {
namespace {

using csv_text::lower;
using csv_text::parse_number;
using csv_text::split_commas;
using csv_text::trim;

/// A whole decimal integer ("3.0", "1e3", "" rejected).
bool parse_integer(const std::string& s, std::int64_t& v) {
  if (s.empty()) return false;
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  const long long r = std::strtoll(b, &e, 10);
  if (e == b || *e != '\0' || errno == ERANGE) return false;
  v = static_cast<std::int64_t>(r);
  return true;
}

std::string where(const std::string& source, size_t line) {
  return source + " line " + std::to_string(line) + ": ";
}

std::string slurp(const std::string& path, const char* what) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(std::string("cannot open ") + what + " '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The common line loop: calls on_comment(line-without-#, lineno) and on_cells(cells, lineno).
template <class Comment, class Cells>
void for_each_line(const std::string& text, const std::string& source, const char* kind, Comment on_comment,
                   Cells on_cells) {
  if (text.find('\0') != std::string::npos)
    throw InputError(source + ": binary data (NUL byte) in a " + kind + " file");
  std::istringstream in(text);
  std::string raw;
  size_t lineno = 0;
  while (std::getline(in, raw)) {
    ++lineno;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      on_comment(line.substr(1), lineno);
      continue;
    }
    on_cells(split_commas(line), line, lineno);
  }
}

}  // namespace

const char* crack_mode_name(CrackMode mode) { return mode == CrackMode::Tension ? "tension" : "shear"; }

CrackRecord parse_cracks_csv(const std::string& text, const std::string& source) {
  CrackRecord rec;
  enum Col { kId, kStep, kStrain, kX, kY, kZ, kNx, kNy, kNz, kLength, kMode, kGrainA, kGrainB, kNCols };
  static const char* const kNames[kNCols] = {"id", "step", "axial_strain", "x_m", "y_m", "z_m", "nx",
                                             "ny", "nz", "length_m", "mode", "grain_a", "grain_b"};
  int col[kNCols];
  for (int& c : col) c = -1;
  size_t ncols = 0;
  bool header = false, any_3d = false;
  std::unordered_map<std::int64_t, size_t> id_line;
  auto on_comment = [&](const std::string& body, size_t lineno) {
    std::istringstream hs(body);
    std::string key;
    hs >> key;
    if (key == "box") {
      if (rec.has_box) throw InputError(where(source, lineno) + "a second '# box' line (one box per record)");
      std::string rest;
      std::getline(hs, rest);
      const std::string err = csv_text::parse_box_numbers(rest, rec.box.lo, rec.box.hi);
      if (!err.empty()) throw InputError(where(source, lineno) + err);
      rec.has_box = true;
    } else if (key == "n_bonds") {
      std::string tok;
      std::int64_t n = 0;
      if (!(hs >> tok) || !parse_integer(tok, n) || n < 0)
        throw InputError(where(source, lineno) + "'# n_bonds' needs a non-negative whole number");
      rec.n_bonds = static_cast<long>(n);
    }
  };
  auto on_cells = [&](const std::vector<std::string>& cells, const std::string& line, size_t lineno) {
    if (!header) {
      ncols = cells.size();
      for (size_t c = 0; c < cells.size(); ++c) {
        const std::string name = lower(cells[c]);
        for (int k = 0; k < kNCols; ++k)
          if (name == kNames[k]) {
            if (col[k] >= 0) throw InputError(where(source, lineno) + "column '" + name + "' appears twice");
            col[k] = static_cast<int>(c);
          }
      }
      for (int k = 0; k < kNCols; ++k) {
        if (k == kZ || k == kNz) continue;
        if (col[k] < 0)
          throw InputError(where(source, lineno) + "header lacks the column '" + kNames[k] + "'; got '" + line + "'");
      }
      if ((col[kZ] < 0) != (col[kNz] < 0))
        throw InputError(where(source, lineno) + "columns 'z_m' and 'nz' come together (both or neither)");
      header = true;
      return;
    }
    if (cells.size() != ncols)
      throw InputError(where(source, lineno) + "expected " + std::to_string(ncols) + " columns, found " +
                       std::to_string(cells.size()) + " (truncated or malformed row)");
    auto num = [&](int k) {
      double v;
      const std::string& s = cells[size_t(col[k])];
      if (!parse_number(s, v))
        throw InputError(where(source, lineno) + "column '" + kNames[k] + "': '" + s + "' is not a finite number");
      return v;
    };
    auto integer = [&](int k) {
      std::int64_t v;
      const std::string& s = cells[size_t(col[k])];
      if (!parse_integer(s, v))
        throw InputError(where(source, lineno) + "column '" + kNames[k] + "': '" + s + "' is not a whole number");
      return v;
    };
    Crack c;
    c.id = integer(kId);
    c.step = static_cast<long>(integer(kStep));
    c.axial_strain = num(kStrain);
    c.x_m = Vec3(num(kX), num(kY), col[kZ] >= 0 ? num(kZ) : 0.0);
    c.normal = Vec3(num(kNx), num(kNy), col[kNz] >= 0 ? num(kNz) : 0.0);
    c.length_m = num(kLength);
    c.grain_a = integer(kGrainA);
    c.grain_b = integer(kGrainB);
    const std::string mode = lower(cells[size_t(col[kMode])]);
    if (mode == "tension") c.mode = CrackMode::Tension;
    else if (mode == "shear") c.mode = CrackMode::Shear;
    else
      throw InputError(where(source, lineno) + "column 'mode': '" + cells[size_t(col[kMode])] +
                       "' is neither tension nor shear");
    const double nn = c.normal.norm();
    if (!(std::abs(nn - 1.0) <= 1e-6))
      throw InputError(where(source, lineno) + "columns 'nx', 'ny', 'nz': the normal is not a unit vector (|n| = " +
                       std::to_string(nn) + ")");
    c.normal /= nn;
    if (!(c.length_m > 0))
      throw InputError(where(source, lineno) + "column 'length_m': " + cells[size_t(col[kLength])] +
                       " is not positive");
    const auto [it, fresh] = id_line.emplace(c.id, lineno);
    if (!fresh)
      throw InputError(where(source, lineno) + "column 'id': " + std::to_string(c.id) + " repeats line " +
                       std::to_string(it->second));
    if (c.x_m.z() != 0.0 || c.normal.z() != 0.0) any_3d = true;
    rec.cracks.push_back(c);
  };
  for_each_line(text, source, "crack CSV", on_comment, on_cells);
  if (!header) throw InputError(source + ": no header line (empty or comment-only crack file)");
  rec.dimension = any_3d ? 3 : 2;
  return rec;
}

CrackRecord read_cracks_csv(const std::string& path) { return parse_cracks_csv(slurp(path, "crack file"), path); }

void write_cracks_csv(const std::string& path, const CrackRecord& rec) {
  if (rec.dimension != 2 && rec.dimension != 3)
    throw InputError("write_cracks_csv: dimension must be 2 or 3, not " + std::to_string(rec.dimension));
  std::ostringstream o;
  o << "# sedrock cracks v1 (SI units: metres; one broken bond a row; " << rec.dimension << "D)\n";
  o << std::setprecision(17);
  if (rec.has_box)
    o << "# box " << rec.box.lo[0] << ' ' << rec.box.hi[0] << ' ' << rec.box.lo[1] << ' ' << rec.box.hi[1] << ' '
      << rec.box.lo[2] << ' ' << rec.box.hi[2] << "\n";
  if (rec.n_bonds >= 0) o << "# n_bonds " << rec.n_bonds << "\n";
  o << "id,step,axial_strain,x_m,y_m,z_m,nx,ny,nz,length_m,mode,grain_a,grain_b\n";
  for (const auto& c : rec.cracks) {
    const std::string who = "write_cracks_csv: crack " + std::to_string(c.id) + ": ";
    if (!c.x_m.allFinite() || !c.normal.allFinite() || !std::isfinite(c.axial_strain))
      throw InputError(who + "a value is not finite");
    if (!(c.length_m > 0) || !std::isfinite(c.length_m)) throw InputError(who + "length_m must be positive");
    if (rec.dimension == 2 && (c.x_m.z() != 0.0 || c.normal.z() != 0.0))
      throw InputError(who + "a 2D record needs z = 0 and nz = 0");
    o << c.id << ',' << c.step << ',' << c.axial_strain << ',' << c.x_m.x() << ',' << c.x_m.y() << ','
      << c.x_m.z() << ',' << c.normal.x() << ',' << c.normal.y() << ',' << c.normal.z() << ',' << c.length_m << ','
      << crack_mode_name(c.mode) << ',' << c.grain_a << ',' << c.grain_b << '\n';
  }
  write_file_atomic(path, o.str());
}

int StressStrainTable::column(const std::string& name) const {
  const std::string n = lower(name);
  for (size_t c = 0; c < columns.size(); ++c)
    if (lower(columns[c]) == n) return static_cast<int>(c);
  return -1;
}

StressStrainTable parse_stress_strain_csv(const std::string& text, const std::string& source) {
  StressStrainTable t;
  bool header = false;
  size_t header_line = 0;
  auto on_comment = [](const std::string&, size_t) {};
  auto on_cells = [&](const std::vector<std::string>& cells, const std::string&, size_t lineno) {
    if (!header) {
      for (const auto& c : cells) {
        if (c.empty()) throw InputError(where(source, lineno) + "empty column name in the header");
        t.columns.push_back(c);
        if (t.column(c) != static_cast<int>(t.columns.size()) - 1)
          throw InputError(where(source, lineno) + "column '" + c + "' appears twice");
      }
      for (const char* req : {"step", "axial_strain", "sigma1_pa"})
        if (t.column(req) < 0)
          throw InputError(where(source, lineno) + "header lacks the column '" + req + "'");
      header = true;
      header_line = lineno;
      return;
    }
    if (cells.size() != t.columns.size())
      throw InputError(where(source, lineno) + "expected " + std::to_string(t.columns.size()) + " columns, found " +
                       std::to_string(cells.size()) + " (truncated or malformed row)");
    std::vector<double> row(cells.size());
    for (size_t c = 0; c < cells.size(); ++c)
      if (!parse_number(cells[c], row[c]))
        throw InputError(where(source, lineno) + "column '" + t.columns[c] + "': '" + cells[c] +
                         "' is not a finite number");
    t.rows.push_back(std::move(row));
  };
  for_each_line(text, source, "stress-strain CSV", on_comment, on_cells);
  if (!header) throw InputError(source + ": no header line (empty or comment-only stress-strain file)");
  if (t.rows.empty()) throw InputError(where(source, header_line) + "no rows after the header");
  return t;
}

StressStrainTable read_stress_strain_csv(const std::string& path) {
  return parse_stress_strain_csv(slurp(path, "stress-strain file"), path);
}

}  // namespace sedrock::dem
