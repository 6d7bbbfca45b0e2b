// Binary checkpoints: the complete solver state, so that a resumed run is bitwise identical to the
// uninterrupted one at the same thread count (same binary).
//
// Format 6: magic "SDRKCKP6" (the last byte the format digit), the format number (uint32), then every field written on its own
// (scalars as their bytes, arrays as a uint64 count followed by the elements; a struct is never
// written as a block, so a change of a struct cannot be misread silently: it changes the format
// number), the producer string (app and stage), and last a 64-bit FNV-1a checksum of everything
// before it. The reader checks the magic, the format, the checksum, the producer if asked, and
// every index against its array before the state is used. Written atomically. Format 3 added the
// thread split (drawn at each list build), the periodic axes and the pairs' periodic images;
// format 2 files are still read (the split is redrawn, nothing is periodic). Format 4 added each
// bond's area, own springs, force-free contact overlap and contact history (cement bonds) and the
// pending state; older files get the contact bond's area. Format 5 added material.spin_drag (older
// files: true, the only behaviour they knew). Format 6 made the contact law a choice: the law's
// name and its SI settings ([contact]) replace the model number, the law writes its own constants
// (Law::fields) for the grains and for each wall, the contact bonds' linear constants follow, and
// each wall keeps the sum of its contacts' stiffness (the servo's gain). Older files ran the linear
// law: their constants serve the law and the bonds alike.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

namespace {
constexpr char kMagic[8] = {'S', 'D', 'R', 'K', 'C', 'K', 'P', '6'};  // the last byte: the format's digit
constexpr std::uint32_t kFormat = 6;
constexpr std::uint32_t kOldestFormat = 2;

std::uint64_t fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

struct Writer {
  std::ostringstream o;
  std::string path;
  std::uint32_t format = kFormat;
  template <class T>
  void raw(const T& v) {
    static_assert(std::is_arithmetic_v<T>, "fields are written one scalar at a time");
    o.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void f(double& v) { raw(v); }
  void f(int& v) { raw(v); }
  void f(long& v) { raw(v); }
  void f(std::uint64_t& v) { raw(v); }
  void f(bool& v) { unsigned char c = v ? 1 : 0; raw(c); }
  void f(unsigned char& v) { raw(v); }
  void f(Vec3& v) { raw(v.x()); raw(v.y()); raw(v.z()); }
  void f(std::string& v) {
    std::uint64_t n = v.size();
    raw(n);
    o.write(v.data(), std::streamsize(n));
  }
  template <class T>
  void count(std::vector<T>& v) {
    std::uint64_t n = v.size();
    raw(n);
  }
};

struct Reader {
  const std::string& s;
  std::size_t pos = 0;
  std::size_t end = 0;
  std::string path;
  std::uint32_t format = kFormat;
  void need(std::size_t n) {
    if (n > end - pos) throw InputError("checkpoint '" + path + "' is truncated");
  }
  template <class T>
  void raw(T& v) {
    need(sizeof(T));
    std::memcpy(&v, s.data() + pos, sizeof(T));
    pos += sizeof(T);
  }
  void f(double& v) { raw(v); }
  void f(int& v) { raw(v); }
  void f(long& v) { raw(v); }
  void f(std::uint64_t& v) { raw(v); }
  void f(bool& v) {
    unsigned char c;
    raw(c);
    if (c > 1) throw InputError("checkpoint '" + path + "' is corrupt (a flag is not 0 or 1)");
    v = c != 0;
  }
  void f(unsigned char& v) { raw(v); }
  void f(Vec3& v) { raw(v.x()); raw(v.y()); raw(v.z()); }
  void f(std::string& v) {
    std::uint64_t n;
    raw(n);
    need(n);
    v.assign(s.data() + pos, n);
    pos += n;
  }
  template <class T>
  void count(std::vector<T>& v) {
    std::uint64_t n;
    raw(n);
    if (n > end - pos) throw InputError("checkpoint '" + path + "' is truncated");  // each element >= 1 byte
    v.resize(n);
  }
};

template <class IO, class T>
void each(IO& io, std::vector<T>& v) {
  io.count(v);
  for (auto& e : v) io.f(e);
}

// The contact law's settings: its name and its SI constants by key (format 6).
template <class IO>
void law_settings(IO& io, LawSettings& ls) {
  io.f(ls.model);
  std::vector<std::pair<std::string, double>> kv(ls.values.begin(), ls.values.end());
  io.count(kv);
  for (auto& [key, value] : kv) {
    io.f(key);
    io.f(value);
  }
  ls.values = std::map<std::string, double>(kv.begin(), kv.end());
}

// Constants of the law at `index`, written by the law itself; read into a fresh alternative.
template <class IO>
void law_params(IO& io, std::size_t index, LawParams& p) {
  ContactLaws::with(index, [&](auto law) {
    using Law = decltype(law);
    using P = typename Law::Params;
    if (!std::holds_alternative<P>(p)) p = P{};
    Law::fields(io, std::get<P>(p));
  });
}
}  // namespace

struct CheckpointIO {
  template <class IO>
  static void fields(IO& io, System& s) {
    auto& c = s.config_;
    io.f(c.dimension);
    auto& m = c.material;
    io.f(m.density_kg_m3); io.f(m.kn_N_m); io.f(m.kt_N_m); io.f(m.friction); io.f(m.cohesion_N);
    io.f(m.beta_s); io.f(m.gamma_n_per_s); io.f(m.alpha_per_s); io.f(m.local_damping);
    if (io.format >= 5) io.f(m.spin_drag);
    else m.spin_drag = true;
    if (io.format >= 6) {
      law_settings(io, c.contact);
    } else {
      int model = 0;  // formats 2-5: the only law was linear, number 0
      io.f(model);
      if (model != 0) throw InputError("checkpoint '" + io.path + "' is corrupt: contact model " + std::to_string(model));
      c.contact = LawSettings{};
    }
    try {
      s.law_index_ = ContactLaws::index_of(c.contact.model);
    } catch (const InputError& e) {
      throw InputError("checkpoint '" + io.path + "': " + e.what());
    }
    io.f(c.gravity_m_s2); io.f(c.dt_s); io.f(c.skin_m); io.f(c.scale_radius_m); io.f(c.threads);
    io.f(c.sort_every_builds); io.f(c.disk_thickness_m); io.f(c.dimensionless); io.f(c.allow_large_dt);
    if (io.format >= 3)
      for (int a = 0; a < 3; ++a) {
        io.f(c.periodic[std::size_t(a)]);
        io.f(c.period_lo_m[std::size_t(a)]);
        io.f(c.period_hi_m[std::size_t(a)]);
      }
    io.f(s.scales_.length_m); io.f(s.scales_.mass_kg); io.f(s.scales_.stiffness_N_m);
    io.f(s.dimensionless_);
    io.f(s.initialized_);
    io.f(s.L_); io.f(s.T_); io.f(s.V_); io.f(s.F_); io.f(s.M_);
    if (io.format >= 6) {
      law_params(io, s.law_index_, s.law_);
      LinearLaw::fields(io, s.bond_law_);
    } else {
      law_params(io, 0, s.law_);  // the linear law's constants, which the bonds used too
      s.bond_law_ = std::get<LinearLaw::Params>(s.law_);
    }
    io.f(s.alpha_); io.f(s.dt_); io.f(s.g_);
    auto& p = s.p_;
    each(io, p.id); each(io, p.tag); each(io, p.x); each(io, p.v); each(io, p.w); each(io, p.f); each(io, p.t);
    each(io, p.r); each(io, p.m); each(io, p.inv_m); each(io, p.inv_I);
    auto& nl = s.nlist_;
    io.f(nl.skin);
    each(io, nl.offsets); each(io, nl.partners); each(io, nl.shear); each(io, nl.touching); each(io, nl.bond_of);
    if (io.format >= 3) each(io, nl.image);
    each(io, nl.ref_x);
    io.f(nl.builds);
    io.count(s.walls_.planes);
    for (auto& w : s.walls_.planes) {
      io.f(w.point); io.f(w.normal); io.f(w.velocity);
      int mode = static_cast<int>(w.mode);
      io.f(mode);
      w.mode = static_cast<WallMode>(mode);
      law_params(io, s.law_index_, w.contact);
      io.f(w.servo_target_stress); io.f(w.servo_gain); io.f(w.servo_max_speed); io.f(w.servo_alpha); io.f(w.servo_integral_gain); io.f(w.servo_error_sum);
      io.f(w.area);
      for (int& a : w.area_walls) io.f(a);
      io.f(w.area_factor);
      io.f(w.force);
      io.f(w.contacts);
      if (io.format >= 6) io.f(w.stiffness_sum);
    }
    io.count(s.walls_.shear);
    for (auto& ws : s.walls_.shear) each(io, ws);
    std::vector<unsigned char> wf(s.walls_.friction_set.begin(), s.walls_.friction_set.end());
    each(io, wf);
    s.walls_.friction_set.assign(wf.begin(), wf.end());
    each(io, s.walls_.reference_point);
    each(io, s.split_.row_contacts);  // decides the thread split, hence the summation order
    if (io.format >= 3) {
      each(io, s.split_.bounds);
      io.f(s.split_.drawn_at_build);
    }
    s.walls_.candidates.clear();       // derived: rebuilt on the next step (a superset gives identical forces)
    auto& b = s.bonds_;
    each(io, b.tag_a); each(io, b.tag_b);
    io.count(b.constants);
    for (auto& k : b.constants) {
      io.f(k.normal_strength_force); io.f(k.shear_strength_force); io.f(k.overlap_ref);
      if (io.format >= 4) { io.f(k.area); io.f(k.kn); io.f(k.kt); io.f(k.contact_ref); }
    }
    each(io, b.shear); each(io, b.state); each(io, b.break_step);
    if (io.format >= 4) each(io, b.contact_shear);
    else b.contact_shear.assign(b.shear.size(), Vec3::Zero());
    io.f(s.bonds_unbreakable_);
    if (io.format >= 4) io.f(s.forces_stale_);
    io.f(s.step_);
    io.f(s.time_);
    auto& st = s.stats_;
    io.f(st.mean_unbalanced_N); io.f(st.mean_contact_N); io.f(st.max_unbalanced_N); io.f(st.max_contact_N);
    io.f(st.contacts); io.f(st.wall_contacts); io.f(st.max_overlap_m); io.f(st.floating);
    io.f(s.stats_interval_);
    io.f(s.stats_valid_);
    io.f(s.producer_);
    io.f(s.protocol_state_);
    io.f(s.growth_since_build_);
  }
};

void System::save_checkpoint(const std::string& path) const {
  Writer w;
  w.o.write(kMagic, 8);
  std::uint32_t fmt = kFormat;
  w.raw(fmt);
  CheckpointIO::fields(w, const_cast<System&>(*this));
  std::string data = w.o.str();
  const std::uint64_t sum = fnv1a(data.data(), data.size());
  data.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  write_file_atomic(path, data);
}

void System::validate_after_load(const std::string& path) const {
  auto bad = [&](const std::string& what) { throw InputError("checkpoint '" + path + "' is corrupt: " + what); };
  const std::size_t n = p_.size();
  try {
    validate_config(config_);
  } catch (const InputError& e) {
    bad(std::string("its configuration: ") + e.what());
  }
  auto finite_pos = [&](double v, const char* what) {
    if (!std::isfinite(v) || !(v > 0)) bad(what);
  };
  finite_pos(L_, "length scale");
  finite_pos(T_, "time scale");
  finite_pos(V_, "velocity scale");
  finite_pos(F_, "force scale");
  finite_pos(M_, "mass scale");
  finite_pos(dt_, "time step");
  if (!std::isfinite(alpha_) || alpha_ < 0) bad("drag");
  if (!std::isfinite(time_) || step_ < 0) bad("time or step");
  if (stats_interval_ < 1) bad("statistics interval");
  if (!std::isfinite(growth_since_build_) || growth_since_build_ < 0) bad("growth since the last list build");
  if (p_.id.size() != n || p_.tag.size() != n || p_.v.size() != n || p_.w.size() != n || p_.f.size() != n ||
      p_.t.size() != n || p_.r.size() != n || p_.m.size() != n || p_.inv_m.size() != n || p_.inv_I.size() != n)
    bad("particle arrays of different lengths");
  std::vector<char> seen(n, 0);
  for (int t : p_.tag) {
    if (t < 0 || std::size_t(t) >= n || seen[std::size_t(t)]) bad("particle tags are not a permutation");
    seen[std::size_t(t)] = 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!p_.x[i].allFinite() || !p_.v[i].allFinite() || !p_.w[i].allFinite() || !(p_.r[i] > 0) ||
        !std::isfinite(p_.r[i]) || !(p_.m[i] > 0) || !std::isfinite(p_.m[i]) || !std::isfinite(p_.inv_m[i]) ||
        !std::isfinite(p_.inv_I[i]))
      bad("particle state");
  const auto& nl = nlist_;
  // A NaN skin once reached the cell grid as a NaN cell count (found by fuzz_checkpoint).
  if (!std::isfinite(nl.skin) || nl.skin < 0) bad("neighbour list skin");
  if (!nl.offsets.empty()) {
    if (nl.offsets.size() != n + 1 || nl.offsets[0] != 0) bad("neighbour list offsets");
    for (std::size_t i = 0; i < n; ++i)
      if (nl.offsets[i + 1] < nl.offsets[i]) bad("neighbour list offsets");
    const std::size_t np = std::size_t(nl.offsets[n]);
    if (nl.partners.size() != np || nl.shear.size() != np || nl.touching.size() != np) bad("neighbour list sizes");
    if (!nl.bond_of.empty() && nl.bond_of.size() != np) bad("neighbour list bond map");
    if (config_.any_periodic() ? nl.image.size() != np : !nl.image.empty()) bad("neighbour list periodic images");
    for (unsigned char c : nl.image)
      if (c > 26) bad("neighbour list periodic image");
    for (std::size_t i = 0; i < n; ++i)
      for (int k = nl.offsets[i]; k < nl.offsets[i + 1]; ++k) {
        const int j = nl.partners[std::size_t(k)];
        if (j <= int(i) || std::size_t(j) >= n) bad("neighbour index out of range");
        const unsigned char tk = nl.touching[std::size_t(k)];
        if (tk > pair_kind::CementContact) bad("neighbour contact flag");
        if (tk == pair_kind::Bonded || tk == pair_kind::CementContact) {
          if (nl.bond_of.empty()) bad("bonded pair without a bond map");
          const int b = nl.bond_of[std::size_t(k)];
          if (b < 0 || std::size_t(b) >= bonds_.size()) bad("bond index out of range");
        }
      }
  }
  if (!nl.ref_x.empty() && nl.ref_x.size() != n) bad("neighbour reference positions");
  if (walls_.shear.size() != walls_.size()) bad("wall histories");
  for (const auto& ws : walls_.shear)
    if (ws.size() != n) bad("wall histories");
  for (const auto& w : walls_.planes) {
    if (int(w.mode) < 0 || int(w.mode) > 2) bad("wall mode");
    if (!w.point.allFinite() || !w.velocity.allFinite() || !(std::abs(w.normal.norm() - 1) < 1e-9)) bad("wall geometry");
    for (int a : w.area_walls)
      if (a < -1 || a >= int(walls_.size())) bad("wall area reference");
    for (int q = 0; q < 4; q += 2)  // the walls bounding the loaded length come in pairs
      if ((w.area_walls[std::size_t(q)] < 0) != (w.area_walls[std::size_t(q) + 1] < 0)) bad("wall area reference");
    if (!std::isfinite(w.area_factor) || !std::isfinite(w.area)) bad("wall area");
  }
  if (!split_.row_contacts.empty() && split_.row_contacts.size() != n) bad("thread cost model");
  if (!split_.bounds.empty()) {
    if (split_.bounds.size() < 2 || split_.bounds.size() > 257 || split_.bounds.front() != 0 ||
        std::size_t(split_.bounds.back()) != n)
      bad("thread split");
    for (std::size_t t = 1; t < split_.bounds.size(); ++t)
      if (split_.bounds[t] < split_.bounds[t - 1]) bad("thread split");
  }
  const std::size_t nb = bonds_.size();
  if (bonds_.tag_b.size() != nb || bonds_.constants.size() != nb || bonds_.shear.size() != nb ||
      bonds_.contact_shear.size() != nb ||
      bonds_.state.size() != nb || bonds_.break_step.size() != nb)
    bad("bond arrays of different lengths");
  for (std::size_t b = 0; b < nb; ++b) {
    if (bonds_.tag_a[b] < 0 || bonds_.tag_b[b] <= bonds_.tag_a[b] || std::size_t(bonds_.tag_b[b]) >= n)
      bad("bond grain tags");
    if (bonds_.state[b] > 3) bad("bond state");
  }
  if (law_index_ >= ContactLaws::size) bad("contact law");
}

std::uint64_t System::checkpoint_checksum(const char* data, std::size_t n) { return fnv1a(data, n); }

System System::load_checkpoint(const std::string& path, const std::string& expected_producer) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError("checkpoint '" + path + "' is a directory, not a file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot open checkpoint '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_checkpoint(ss.str(), path, expected_producer);
}

System System::parse_checkpoint(const std::string& data, const std::string& path, const std::string& expected_producer) {
  if (data.size() < 8 || std::memcmp(data.data(), kMagic, 7) != 0)
    throw InputError("'" + path + "' is not a sedrock checkpoint");
  const auto supported = [](std::uint32_t f) { return f >= kOldestFormat && f <= kFormat; };
  const std::string reads = "this build reads formats " + std::to_string(kOldestFormat) + " to " + std::to_string(kFormat);
  if (!(data[7] >= '0' && data[7] <= '9' && supported(std::uint32_t(data[7] - '0'))))
    throw InputError("checkpoint '" + path + "': format " + std::string(1, data[7]) + " is not supported (" + reads + ")");
  if (data.size() < 8 + 4 + 8) throw InputError("checkpoint '" + path + "' is truncated");
  std::uint64_t sum;
  std::memcpy(&sum, data.data() + data.size() - 8, 8);
  if (fnv1a(data.data(), data.size() - 8) != sum)
    throw InputError("checkpoint '" + path + "' is corrupt or truncated (checksum mismatch)");
  Reader r{data, 8, data.size() - 8, path};
  std::uint32_t fmt;
  r.raw(fmt);
  if (!supported(fmt) || fmt != std::uint32_t(data[7] - '0'))
    throw InputError("checkpoint '" + path + "': format " + std::to_string(fmt) + " is not supported (" + reads + ")");
  r.format = fmt;
  System s{SystemConfig{}};
  CheckpointIO::fields(r, s);
  if (r.pos != r.end) throw InputError("checkpoint '" + path + "': trailing bytes");
  s.validate_after_load(path);
  if (s.initialized_) s.set_periodicity();
  if (fmt < 4) s.set_contact_bond_areas();  // older formats: every bond is the paper's contact bond
  if (!expected_producer.empty() && s.producer_ != expected_producer)
    throw InputError("checkpoint '" + path + "' was written by '" + (s.producer_.empty() ? "(unknown)" : s.producer_) +
                     "', not by '" + expected_producer + "'");
  return s;
}

}  // namespace sedrock::dem
