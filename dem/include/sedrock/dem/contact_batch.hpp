// The touching pairs of a block of rows of the pair loop, in structure-of-arrays form, so that
// their geometry (batch_pair_geometry) and their law (the law's eval_batch, or its eval() pair by
// pair) run as vector loops: the pair loop scans a block of rows for touching pairs (their grains
// and list slots land here), evaluates the whole batch, and then applies the forces in list order
// (system_force_pass.hpp); the wall pass batches a wall's touching grains the same way. A batch
// is padded to whole vectors (set_count), so the loops run no scalar remainder. Every lane does
// the scalar code's operations in the scalar code's order, without contraction into fused
// multiply-adds (dem/ is compiled with -ffp-contract=off), so a batch gives the scalar pair loop's
// forces to the bit.
#pragma once
#include <cstddef>
#include <vector>

#include "sedrock/dem/contact_law.hpp"
#include "sedrock/dem/pair_geometry.hpp"
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

/// Where a batch's pairs find their grains: the particle arrays (solver units).
struct PairSources {
  const Vec3* v = nullptr;
  const Vec3* w = nullptr;
  const double* r = nullptr;
  const double* inv_m = nullptr;
  /// Where batch_geometry_packs() says so: the same per grain in one row of 8 doubles,
  /// (v, R, ω, 1/m), 64-byte aligned (pack_motion), read in place of the arrays: one cache line a
  /// grain instead of four. Null: the arrays.
  const double* motion = nullptr;
};

/// Grain i's row of the packed table PairSources::motion: (v_x, v_y, v_z, R, ω_x, ω_y, ω_z, 1/m).
inline void pack_motion(double* motion, int i, const Vec3& v, double r, const Vec3& w, double inv_m) {
  double* q = motion + 8 * static_cast<long>(i);
  q[0] = v.x(), q[1] = v.y(), q[2] = v.z(), q[3] = r;
  q[4] = w.x(), q[5] = w.y(), q[6] = w.z(), q[7] = inv_m;
}

/// @brief Whether batch_pair_geometry has its packed form here (AVX-512 in the CPU): the caller
/// then packs PairSources::motion.
bool batch_geometry_packs();

class ContactBatch {
 public:
  /// The fields of each touching pair c < count(), each an array of capacity() doubles.
  enum Field : int {
    // written by the scan that found the pair: d = x_B − x_A (through the image) and |d|²
    Dx, Dy, Dz, D2,
    // the geometry, written by batch_pair_geometry (PairGeometry's members, and the two radii for
    // batch_torques' lever arms)
    Nx, Ny, Nz, Overlap, Reff, VRx, VRy, VRz, Meff, RA, RB,
    // the tangential history after the law (written back to the list by the pair loop)
    Sx, Sy, Sz,
    // the law's output: the force on B
    Fx, Fy, Fz,
    // batch_torques: the torques on A and on B, R_A (−n × F) and R_B (−n × F)
    TAx, TAy, TAz, TBx, TBy, TBz,
    FieldCount
  };
  int count() const { return count_; }
  int capacity() const { return capacity_; }
  /// Room for at least n pairs, and 8 more (a vector scan stores whole vectors of slots); the
  /// contents are kept only below count().
  void reserve(int n);
  void clear() { count_ = 0; }
  /// Set the count after the index arrays and d (Dx, Dy, Dz, D2) were filled directly (a scan),
  /// and copy the last pair's into the lanes up to vector_count(), so that the vector loops run on
  /// whole vectors (a scalar remainder costs them as much as the vectors before it).
  void set_count(int n) {
    count_ = n;
    pad();
  }
  /// count() rounded up to a whole vector of 8: the lanes from count() on repeat the last pair's
  /// grains, slot and d (set_count), and what the vector loops write there is never read.
  int vector_count() const { return (count_ + 7) / 8 * 8; }
  double* operator[](Field f) { return storage_.data() + offset_ + std::size_t(f) * std::size_t(capacity_); }
  const double* operator[](Field f) const {
    return storage_.data() + offset_ + std::size_t(f) * std::size_t(capacity_);
  }
  /// Per pair c: grain A (the row), grain B (the partner) and the list slot (its history).
  int* a() { return index_.data(); }
  int* b() { return index_.data() + capacity_ + 8; }
  int* slot() { return index_.data() + 2 * (capacity_ + 8); }
  const int* a() const { return index_.data(); }
  const int* b() const { return index_.data() + capacity_ + 8; }
  const int* slot() const { return index_.data() + 2 * (capacity_ + 8); }

  /// Pair c's geometry, as the law's eval() takes it.
  PairGeometry geometry(int c) const {
    const auto& t = *this;
    return PairGeometry{Vec3(t[Nx][c], t[Ny][c], t[Nz][c]), t[Overlap][c], t[Reff][c],
                        Vec3(t[VRx][c], t[VRy][c], t[VRz][c]), t[Meff][c]};
  }
  Vec3 shear(int c) const { return Vec3((*this)[Sx][c], (*this)[Sy][c], (*this)[Sz][c]); }
  Vec3 normal(int c) const { return Vec3((*this)[Nx][c], (*this)[Ny][c], (*this)[Nz][c]); }
  Vec3 force(int c) const { return Vec3((*this)[Fx][c], (*this)[Fy][c], (*this)[Fz][c]); }
  Vec3 torque_a(int c) const { return Vec3((*this)[TAx][c], (*this)[TAy][c], (*this)[TAz][c]); }
  Vec3 torque_b(int c) const { return Vec3((*this)[TBx][c], (*this)[TBy][c], (*this)[TBz][c]); }
  void set_shear(int c, const Vec3& s) {
    (*this)[Sx][c] = s.x();
    (*this)[Sy][c] = s.y();
    (*this)[Sz][c] = s.z();
  }
  void set_force(int c, const Vec3& f) {
    (*this)[Fx][c] = f.x();
    (*this)[Fy][c] = f.y();
    (*this)[Fz][c] = f.z();
  }

 private:
  void pad();
  std::vector<double> storage_;  // FieldCount arrays of capacity_ doubles from offset_ (64-byte aligned
  std::size_t offset_ = 0;       // when reserved; a copy is correct, if perhaps not aligned)
  std::vector<int> index_;       // a, b, slot: three arrays of capacity_ + 8
  int count_ = 0, capacity_ = 0;
};

/// @brief The geometry of every pair of the batch from its grains and its d (Dx, Dy, Dz, D2), as
/// the scalar pair loop computes it: dist = √|d|², n = d (1/dist),
/// overlap = R_A + R_B − dist, v_rel = (v_B − v_A) − (R_A ω_A + R_B ω_B) × n (the lever arms R_A
/// and R_B), r_eff = R_A R_B/(R_A + R_B), and m_eff = 1/(1/m_A + 1/m_B) when `need_mass` (else 0);
/// and R_A, R_B themselves (RA, RB).
void batch_pair_geometry(ContactBatch& b, const PairSources& src, bool need_mass);

/// @brief The torques of every pair's force F on B: −n × F times the lever arms R_A and R_B (RA and
/// RB, from batch_pair_geometry; the pair loop adds the first to A's torque, the second to B's), as
/// the scalar pair loop computes them.
void batch_torques(ContactBatch& b);

/// @brief The linear law (linear_contact(), contact_law.hpp) over a whole batch: each pair's
/// history read from `shear` (the list's, by slot) and advanced into the batch's Sx, Sy, Sz, and
/// the force on B: to the bit what linear_contact() gives pair by pair.
void linear_contact_batch(ContactBatch& b, const Vec3* shear, double dt, const ContactParams& p);

}  // namespace sedrock::dem
