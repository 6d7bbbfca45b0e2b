// Unit tests: the Verlet list finds exactly the pairs within range, and histories survive a
// rebuild with spatial reordering.
#include <gtest/gtest.h>

#include "sedrock/dem/neighbor_list.hpp"
#include "sedrock/dem/random.hpp"

using namespace sedrock::dem;

namespace {
Particles random_particles(int n, Random& rng) {
  Particles p;
  p.resize(std::size_t(n));
  for (int i = 0; i < n; ++i) {
    p.tag[std::size_t(i)] = i;
    p.id[std::size_t(i)] = i;
    p.x[std::size_t(i)] = Vec3(rng.uniform(0, 20), rng.uniform(0, 20), rng.uniform(0, 20));
    p.r[std::size_t(i)] = rng.uniform(0.5, 1.0);
  }
  return p;
}
}  // namespace

TEST(NeighborList, MatchesBruteForce) {
  Random rng(11);
  Particles p = random_particles(800, rng);
  NeighborList nl;
  nl.skin = 0.3;
  nl.build(p, 3, false);
  long brute = 0;
  for (int i = 0; i < 800; ++i)
    for (int j = i + 1; j < 800; ++j) {
      const double c = p.r[std::size_t(i)] + p.r[std::size_t(j)] + 0.3;
      if ((p.x[std::size_t(i)] - p.x[std::size_t(j)]).squaredNorm() < c * c) ++brute;
    }
  EXPECT_EQ(long(nl.pair_count()), brute);
}

TEST(NeighborList, HistoryCarriedThroughReorder) {
  Random rng(12);
  Particles p = random_particles(500, rng);
  NeighborList nl;
  nl.skin = 0.3;
  nl.build(p, 3, false);
  // Mark each pair's history with a value encoding its tags (oriented low -> high).
  for (int i = 0; i < 500; ++i)
    for (int k = nl.offsets[std::size_t(i)]; k < nl.offsets[std::size_t(i) + 1]; ++k) {
      const int ti = p.tag[std::size_t(i)], tj = p.tag[std::size_t(nl.partners[std::size_t(k)])];
      const double v = std::min(ti, tj) * 1000.0 + std::max(ti, tj);
      nl.shear[std::size_t(k)] = (ti < tj ? 1.0 : -1.0) * Vec3(v, 1, 0);
      nl.touching[std::size_t(k)] = 1;
    }
  const std::size_t pairs = nl.pair_count();
  nl.build(p, 3, true);
  ASSERT_EQ(nl.pair_count(), pairs);
  for (int i = 0; i < 500; ++i)
    for (int k = nl.offsets[std::size_t(i)]; k < nl.offsets[std::size_t(i) + 1]; ++k) {
      const int ti = p.tag[std::size_t(i)], tj = p.tag[std::size_t(nl.partners[std::size_t(k)])];
      const double v = std::min(ti, tj) * 1000.0 + std::max(ti, tj);
      EXPECT_EQ(nl.shear[std::size_t(k)], (ti < tj ? 1.0 : -1.0) * Vec3(v, 1, 0));
    }
}

// The parallel pair search gives the same list, pair for pair, as one thread: rows, partners,
// carried histories, bonded pairs (listed first, whatever the distance) and the bond map.
TEST(NeighborList, ParallelBuildEqualsSerialBuild) {
  Random rng(13);
  Particles p = random_particles(3000, rng);
  BondList bonds;
  for (int b = 0; b < 400; ++b) {  // some bonds between far-apart grains too
    const int a = int(rng.uniform(0, 2999.99)), c = int(rng.uniform(0, 2999.99));
    if (a == c) continue;
    bonds.tag_a.push_back(std::min(a, c));
    bonds.tag_b.push_back(std::max(a, c));
    bonds.constants.push_back(BondConstants{});
    bonds.shear.push_back(Vec3::Zero());
    bonds.state.push_back(static_cast<unsigned char>(b % 5 == 0 ? BondState::BrokenTension : BondState::Intact));
    bonds.break_step.push_back(-1);
  }
  NeighborList serial, parallel;
  serial.skin = parallel.skin = 0.3;
  serial.build(p, 3, false, {}, &bonds, 1);
  // A history on every apart pair, to be carried over by both builds.
  for (std::size_t k = 0; k < serial.pair_count(); ++k)
    if (serial.touching[k] == 0) {
      serial.touching[k] = 1;
      serial.shear[k] = Vec3(double(k), 1, 2);
    }
  parallel = serial;
  serial.build(p, 3, false, {}, &bonds, 1);
  parallel.build(p, 3, false, {}, &bonds, 2);
  EXPECT_EQ(serial.offsets, parallel.offsets);
  EXPECT_EQ(serial.partners, parallel.partners);
  EXPECT_EQ(serial.touching, parallel.touching);
  EXPECT_EQ(serial.bond_of, parallel.bond_of);
  ASSERT_EQ(serial.shear.size(), parallel.shear.size());
  for (std::size_t k = 0; k < serial.shear.size(); ++k) ASSERT_EQ(serial.shear[k], parallel.shear[k]) << k;
  long bonded = 0;
  for (unsigned char t : parallel.touching) bonded += t == 2;
  EXPECT_GT(bonded, 300);
}
