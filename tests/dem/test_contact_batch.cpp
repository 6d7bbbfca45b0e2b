// The pair loop's vector parts against their scalar meaning, to the bit: the batch's geometry
// (from the particle arrays, and from the packed motion rows where the CPU has AVX-512), linear law
// and torques (contact_batch.hpp) against linear_contact() pair by pair, and the vector
// scan (pair_scan.hpp, AVX-512 where the CPU has it) against the scalar scan. A golden run of the
// engine stays byte-identical only if these agree exactly, so every comparison is of bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sedrock/dem/contact_batch.hpp"
#include "sedrock/dem/contact_law.hpp"
#include "sedrock/dem/contact_models.hpp"
#include "sedrock/dem/neighbor_list.hpp"
#include "sedrock/dem/pair_scan.hpp"

using namespace sedrock::dem;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

/// Grains and touching pairs with every branch of the law: new contacts (no history), histories
/// in and out of the tangent plane, slipping and sticking, tiny (subnormal) histories.
struct PairCase {
  std::vector<Vec3> x, v, w, shear;
  std::vector<double> r, inv_m;
  std::vector<int> a, b;
};

PairCase make_pairs(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.5, 1.5);
  PairCase p;
  for (int c = 0; c < n; ++c) {
    const double ra = pos(gen), rb = pos(gen);
    const Vec3 xa(u(gen), u(gen), u(gen));
    Vec3 dir(u(gen), u(gen), u(gen));
    dir.normalize();
    const Vec3 xb = xa + dir * ((ra + rb) * (1 - 0.02 * pos(gen)));  // overlaps of 1-3%
    for (const auto& [x, r] : {std::pair{xa, ra}, std::pair{xb, rb}}) {
      p.x.push_back(x);
      p.r.push_back(r);
      p.v.push_back(Vec3(u(gen), u(gen), u(gen)) * (c % 5 == 0 ? 1e-3 : 1.0));
      p.w.push_back(Vec3(u(gen), u(gen), u(gen)));
      p.inv_m.push_back(pos(gen));
    }
    p.a.push_back(2 * c);
    p.b.push_back(2 * c + 1);
    Vec3 s(u(gen), u(gen), u(gen));
    switch (c % 6) {
      case 0: s.setZero(); break;                                   // a new contact
      case 1: s *= 1e-3; break;                                     // sticks
      case 2: s *= 1e3; break;                                      // slips
      case 3: s -= s.dot(dir) * dir; break;                         // already in the tangent plane
      case 4: s = dir * 1e-2; break;                                // along the normal: nothing left
      default: s *= std::numeric_limits<double>::denorm_min() * 7;  // subnormal
    }
    p.shear.push_back(s);
  }
  return p;
}

void check_linear_batch(const ContactParams& law, double dt, unsigned seed) {
  const int n = 203;  // not a multiple of the vector width
  const PairCase p = make_pairs(n, seed);
  ContactBatch batch;
  batch.reserve(n);
  for (int c = 0; c < n; ++c) {
    const Vec3 d = p.x[std::size_t(p.b[std::size_t(c)])] - p.x[std::size_t(p.a[std::size_t(c)])];
    batch.a()[c] = p.a[std::size_t(c)];
    batch.b()[c] = p.b[std::size_t(c)];
    batch.slot()[c] = c;
    batch[ContactBatch::Dx][c] = d.x();
    batch[ContactBatch::Dy][c] = d.y();
    batch[ContactBatch::Dz][c] = d.z();
    batch[ContactBatch::D2][c] = d.squaredNorm();
  }
  batch.set_count(n);
  ContactBatch packed = batch;  // the same pairs, their geometry from the packed motion rows
  batch_pair_geometry(batch, PairSources{p.v.data(), p.w.data(), p.r.data(), p.inv_m.data()}, law.gamma_n != 0);
  if (batch_geometry_packs()) {
    std::vector<double> storage(8 * p.r.size() + 8);
    double* motion = storage.data() + ((64 - reinterpret_cast<std::uintptr_t>(storage.data()) % 64) % 64) / sizeof(double);
    for (std::size_t g = 0; g < p.r.size(); ++g) pack_motion(motion, int(g), p.v[g], p.r[g], p.w[g], p.inv_m[g]);
    batch_pair_geometry(packed, PairSources{nullptr, nullptr, nullptr, nullptr, motion}, law.gamma_n != 0);
    for (int c = 0; c < n; ++c)
      for (auto f : {ContactBatch::Nx, ContactBatch::Ny, ContactBatch::Nz, ContactBatch::Overlap, ContactBatch::Reff,
                     ContactBatch::VRx, ContactBatch::VRy, ContactBatch::VRz, ContactBatch::Meff, ContactBatch::RA, ContactBatch::RB})
        ASSERT_TRUE(same_bits(packed[f][c], batch[f][c])) << "field " << int(f) << ", pair " << c;
  }
  eval_contact_batch<LinearLaw>(batch, p.shear.data(), dt, law);
  batch_torques(batch);
  int slipped = 0;
  for (int c = 0; c < n; ++c) {
    // The scalar pair loop's arithmetic, as it was written before the batch.
    const int i = p.a[std::size_t(c)], j = p.b[std::size_t(c)];
    const Vec3 d = p.x[std::size_t(j)] - p.x[std::size_t(i)];
    const double ri = p.r[std::size_t(i)], rj = p.r[std::size_t(j)], rs = ri + rj;
    const double dist = std::sqrt(d.squaredNorm());
    const Vec3 nrm = d * (1.0 / dist);
    const Vec3 vrel = p.v[std::size_t(j)] - p.v[std::size_t(i)] - (ri * p.w[std::size_t(i)] + rj * p.w[std::size_t(j)]).cross(nrm);
    const double meff = law.gamma_n != 0 ? 1.0 / (p.inv_m[std::size_t(i)] + p.inv_m[std::size_t(j)]) : 0.0;
    Vec3 s = p.shear[std::size_t(c)];
    const ContactForce cf = linear_contact(nrm, rs - dist, vrel, s, meff, dt, law);
    slipped += cf.slipping;
    const Vec3 tq = -nrm.cross(cf.force_on_b);
    ASSERT_TRUE(same_bits(batch.normal(c), nrm)) << "pair " << c;
    ASSERT_TRUE(same_bits(batch[ContactBatch::Overlap][c], rs - dist)) << "pair " << c;
    ASSERT_TRUE(same_bits(batch.force(c), cf.force_on_b)) << "pair " << c;
    ASSERT_TRUE(same_bits(batch.shear(c), s)) << "pair " << c;
    ASSERT_TRUE(same_bits(batch.torque_a(c), Vec3(ri * tq))) << "pair " << c;
    ASSERT_TRUE(same_bits(batch.torque_b(c), Vec3(rj * tq))) << "pair " << c;
  }
  EXPECT_GT(slipped, 10);   // both branches of the slider were taken
  EXPECT_LT(slipped, n - 10);
}

}  // namespace

TEST(ContactBatch, LinearLawGivesThePairByPairBits) {
  ContactParams law;
  law.kn = 1;
  law.kt = 0.66;
  law.friction = 0.6;
  law.gamma_n = 0.3;
  check_linear_batch(law, 1e-3, 1);
  law.cohesion = 0.01;  // and Eq. 4's stiffness-proportional damping, without the dashpot
  law.beta = 0.05;
  law.gamma_n = 0;
  check_linear_batch(law, 2e-2, 2);
}

TEST(ContactBatch, ALawWithoutABatchLoopGetsItsEvalPairByPair) {
  // Hertz-Mindlin has no eval_batch: eval_contact_batch calls its eval() on each pair's geometry.
  static_assert(!has_eval_batch<HertzMindlinLaw>::value && has_eval_batch<LinearLaw>::value);
  const PairCase p = make_pairs(17, 3);
  ContactBatch batch;
  batch.reserve(17);
  HertzMindlinLaw::Params law;
  law.e_star = 2;
  law.g_star = 0.8;
  law.friction = 0.5;
  law.damping = 0.1;
  law.tangential_damping = 0.5;
  for (int c = 0; c < 17; ++c) {
    batch.slot()[c] = c;
    batch[ContactBatch::Nx][c] = 1, batch[ContactBatch::Ny][c] = 0, batch[ContactBatch::Nz][c] = 0;
    batch[ContactBatch::Overlap][c] = 0.01 * (c + 1);
    batch[ContactBatch::Reff][c] = 0.5;
    batch[ContactBatch::VRx][c] = p.v[std::size_t(c)].x(), batch[ContactBatch::VRy][c] = p.v[std::size_t(c)].y();
    batch[ContactBatch::VRz][c] = p.v[std::size_t(c)].z(), batch[ContactBatch::Meff][c] = 1;
  }
  batch.set_count(17);
  eval_contact_batch<HertzMindlinLaw>(batch, p.shear.data(), 1e-3, law);
  for (int c = 0; c < 17; ++c) {
    Vec3 s = p.shear[std::size_t(c)];
    const ContactForce cf = HertzMindlinLaw::eval(batch.geometry(c), s, 1e-3, law);
    EXPECT_TRUE(same_bits(batch.force(c), cf.force_on_b)) << c;
    EXPECT_TRUE(same_bits(batch.shear(c), s)) << c;
  }
}

namespace {
/// A neighbour list by hand: rows of 0 to 19 partners (beyond a vector of 8 and short of it),
/// distances about the contact distance (some exactly at it), every pair kind, a NaN grain.
struct ScanCase {
  std::vector<Vec3> x;
  std::vector<double> r, xr;
  std::vector<int> off{0}, part;
  std::vector<unsigned char> kinds;
};

ScanCase make_scan_case(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.5, 1.5);
  ScanCase s;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    s.x.emplace_back(u(gen) * 4, u(gen) * 4, u(gen) * 4);
    s.r.push_back(pos(gen));
  }
  s.x[57] = Vec3(std::nan(""), 0, 0);
  for (int i = 0; i < n; ++i) {
    const int len = int(gen() % 20);
    for (int q = 0; q < len; ++q) {
      const int j = int(gen() % n);
      if (q % 7 == 3) {  // exactly at contact: |d|² = (R_i + R_j)² must count as apart
        s.x[std::size_t(j)] = s.x[std::size_t(i)] + Vec3(s.r[std::size_t(i)] + s.r[std::size_t(j)], 0, 0);
      }
      s.part.push_back(j);
      const unsigned k = gen() % 10;
      s.kinds.push_back(k < 5 ? pair_kind::Apart : k < 8 ? pair_kind::Contact : k < 9 ? pair_kind::Bonded
                                                                                : pair_kind::CementContact);
    }
    s.off.push_back(int(s.part.size()));
  }
  s.xr.resize(4 * std::size_t(n) + 4);
  return s;
}
}  // namespace

TEST(PairScan, VectorScanGivesTheScalarScansListsAndBits) {
  if (!pair_scan_packs(false)) GTEST_SKIP() << "no AVX-512 on this CPU: only the scalar scan runs here";
  const ScanCase base = make_scan_case(4);
  const int n = int(base.x.size()), listed = int(base.part.size());
  struct Result {
    std::vector<int> ev, cand, row, partner, row_end;
    std::vector<double> dx, dy, dz, d2;
    std::vector<unsigned char> kinds;
    int ne = 0, nc = 0;
  };
  auto run = [&](bool vector_form, int i0, int i1) {
    ScanCase s = base;
    // A 32-byte aligned (x, y, z, R) table, as System packs it.
    double* xr = s.xr.data() + ((32 - reinterpret_cast<std::uintptr_t>(s.xr.data()) % 32) % 32) / sizeof(double);
    for (int i = 0; i < n; ++i)
      for (int q = 0; q < 3; ++q) xr[4 * i + q] = s.x[std::size_t(i)][q], xr[4 * i + 3] = s.r[std::size_t(i)];
    Result r;
    for (auto* v : {&r.ev, &r.cand, &r.row, &r.partner}) v->assign(std::size_t(listed) + 8, -1);
    for (auto* v : {&r.dx, &r.dy, &r.dz, &r.d2}) v->assign(std::size_t(listed) + 8, 0.0);
    r.row_end.assign(std::size_t(n), -1);
    PairScanInput in{s.off.data(), s.part.data(), s.kinds.data(), s.x.data(), s.r.data()};
    in.xr = vector_form ? xr : nullptr;
    PairScanOutput out;
    out.events = r.ev.data(), out.touching = r.cand.data(), out.touching_row = r.row.data();
    out.touching_partner = r.partner.data(), out.row_end = r.row_end.data();
    out.dx = r.dx.data(), out.dy = r.dy.data(), out.dz = r.dz.data(), out.d2 = r.d2.data();
    scan_pair_rows(in, i0, i1, out);
    r.ne = out.n_events, r.nc = out.n_touching;
    r.kinds = s.kinds;
    return r;
  };
  for (const auto& [i0, i1] : {std::pair{0, n}, std::pair{13, 14}, std::pair{100, 180}}) {
    const Result a = run(false, i0, i1), b = run(true, i0, i1);
    ASSERT_EQ(a.ne, b.ne);
    ASSERT_EQ(a.nc, b.nc);
    EXPECT_GT(a.nc, 0);
    for (int e = 0; e < a.ne; ++e) ASSERT_EQ(a.ev[std::size_t(e)], b.ev[std::size_t(e)]) << e;
    for (int c = 0; c < a.nc; ++c) {
      const std::size_t q = std::size_t(c);
      ASSERT_EQ(a.cand[q], b.cand[q]) << c;
      ASSERT_EQ(a.row[q], b.row[q]) << c;
      ASSERT_EQ(a.partner[q], b.partner[q]) << c;
      ASSERT_TRUE(same_bits(a.dx[q], b.dx[q]) && same_bits(a.dy[q], b.dy[q]) && same_bits(a.dz[q], b.dz[q]) &&
                  same_bits(a.d2[q], b.d2[q]))
          << c;
    }
    for (int i = i0; i < i1; ++i) ASSERT_EQ(a.row_end[std::size_t(i - i0)], b.row_end[std::size_t(i - i0)]) << i;
    EXPECT_EQ(a.kinds, b.kinds);
  }
}

TEST(PairScan, ScalarScanSortsPairsByKindAndDistance) {
  // The meaning, on its own: bonds and cement contacts are events whatever the distance; another
  // pair touches when !(|d|² >= (R_i + R_j)²) (so a NaN distance touches, and exact contact does
  // not); a pair that does not touch becomes Apart.
  std::vector<Vec3> x{{0, 0, 0}, {1.5, 0, 0}, {2, 0, 0}, {5, 0, 0}, {std::nan(""), 0, 0}};
  std::vector<double> r{1, 1, 1, 1, 1};
  std::vector<int> off{0, 5, 5, 5, 5, 5}, part{1, 2, 3, 3, 4};
  std::vector<unsigned char> kinds{pair_kind::Contact, pair_kind::Contact, pair_kind::Contact, pair_kind::Bonded,
                                   pair_kind::Apart};
  std::vector<int> ev(16, -1), cand(16, -1), row(16, -1), partner(16, -1), row_end(5, -1);
  std::vector<double> dx(16), dy(16), dz(16), d2(16);
  PairScanInput in{off.data(), part.data(), kinds.data(), x.data(), r.data()};
  PairScanOutput out;
  out.events = ev.data(), out.touching = cand.data(), out.touching_row = row.data();
  out.touching_partner = partner.data(), out.row_end = row_end.data();
  out.dx = dx.data(), out.dy = dy.data(), out.dz = dz.data(), out.d2 = d2.data();
  scan_pair_rows(in, 0, 1, out);
  EXPECT_EQ(out.n_events, 3);
  EXPECT_EQ(out.n_touching, 2);
  EXPECT_EQ((std::vector<int>{ev[0], ev[1], ev[2]}), (std::vector<int>{0, 3, 4}));
  EXPECT_EQ((std::vector<int>{cand[0], cand[1]}), (std::vector<int>{0, 4}));
  EXPECT_EQ(partner[0], 1);
  EXPECT_EQ(d2[0], 2.25);
  EXPECT_EQ(row_end[0], 3);
  EXPECT_EQ(kinds, (std::vector<unsigned char>{pair_kind::Contact, pair_kind::Apart, pair_kind::Apart,
                                               pair_kind::Bonded, pair_kind::Apart}));
}
