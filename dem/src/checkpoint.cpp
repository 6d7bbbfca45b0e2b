// Binary checkpoints: the complete solver state, so that a resumed run is bitwise identical to the
// uninterrupted one at the same thread count (same binary). Format: magic, format version, then
// each field as raw bytes with its element count. Written atomically.
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/system.hpp"

namespace sedrock::dem {

namespace {
constexpr char kMagic[8] = {'S', 'D', 'R', 'K', 'C', 'K', 'P', '1'};
constexpr std::uint32_t kFormat = 1;

struct Writer {
  std::ostringstream o;
  template <class T>
  void pod(const T& v) {
    // Raw bytes: T is a plain aggregate of doubles/ints (Eigen fixed-size vectors included).
    o.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    pod(n);
    if (n) o.write(reinterpret_cast<const char*>(v.data()), std::streamsize(n * sizeof(T)));
  }
};

struct Reader {
  const std::string& s;
  std::size_t pos = 0;
  std::string path;
  void need(std::size_t n) {
    if (pos + n > s.size()) throw InputError("checkpoint '" + path + "' is truncated");
  }
  template <class T>
  void pod(T& v) {
    need(sizeof(T));
    std::memcpy(static_cast<void*>(&v), s.data() + pos, sizeof(T));
    pos += sizeof(T);
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n;
    pod(n);
    if (n > (s.size() - pos) / sizeof(T)) throw InputError("checkpoint '" + path + "' is truncated");
    v.resize(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), s.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
};
}  // namespace

struct CheckpointIO {
  template <class IO>
  static void fields(IO& io, System& s) {
    io.pod(s.config_.dimension);
    io.pod(s.config_.material);
    io.pod(s.config_.gravity_m_s2);
    io.pod(s.config_.dt_s);
    io.pod(s.config_.skin_m);
    io.pod(s.config_.scale_radius_m);
    io.pod(s.config_.threads);
    io.pod(s.config_.sort_every_builds);
    io.pod(s.config_.disk_thickness_m);
    io.pod(s.config_.dimensionless);
    io.pod(s.config_.allow_large_dt);
    io.pod(s.scales_);
    io.pod(s.dimensionless_);
    io.pod(s.initialized_);
    io.pod(s.L_); io.pod(s.T_); io.pod(s.V_); io.pod(s.F_); io.pod(s.M_);
    io.pod(s.law_); io.pod(s.alpha_); io.pod(s.dt_); io.pod(s.g_);
    auto& p = s.p_;
    io.vec(p.id); io.vec(p.tag); io.vec(p.x); io.vec(p.v); io.vec(p.w); io.vec(p.f); io.vec(p.t);
    io.vec(p.r); io.vec(p.m); io.vec(p.inv_m); io.vec(p.inv_I);
    auto& nl = s.nlist_;
    io.pod(nl.skin); io.vec(nl.offsets); io.vec(nl.partners); io.vec(nl.shear); io.vec(nl.touching); io.vec(nl.ref_x);
    io.pod(nl.builds);
    io.vec(s.walls_);
    std::uint64_t nw = s.wall_shear_.size();
    io.pod(nw);
    s.wall_shear_.resize(nw);
    for (auto& ws : s.wall_shear_) io.vec(ws);
    std::vector<char> wf(s.wall_friction_set_.begin(), s.wall_friction_set_.end());
    io.vec(wf);
    s.wall_friction_set_.assign(wf.begin(), wf.end());
    io.vec(s.wall_ref_point_);
    io.vec(s.row_contacts_);  // decides the thread split, hence the summation order
    s.wall_cand_.clear();  // derived: rebuilt on the next step (a superset gives identical forces)
    io.pod(s.step_);
    io.pod(s.time_);
    io.pod(s.stats_);
  }
};

void System::save_checkpoint(const std::string& path) const {
  Writer w;
  w.o.write(kMagic, 8);
  w.pod(kFormat);
  CheckpointIO::fields(w, const_cast<System&>(*this));
  write_file_atomic(path, w.o.str());
}

System System::load_checkpoint(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError("cannot open checkpoint '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  const std::string data = ss.str();
  if (data.size() < 12 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw InputError("'" + path + "' is not a sedrock checkpoint");
  Reader r{data, 8, path};
  std::uint32_t fmt;
  r.pod(fmt);
  if (fmt != kFormat) throw InputError("checkpoint '" + path + "': unsupported format version");
  System s{SystemConfig{}};
  CheckpointIO::fields(r, s);
  if (r.pos != data.size()) throw InputError("checkpoint '" + path + "': trailing bytes");
  return s;
}

}  // namespace sedrock::dem
