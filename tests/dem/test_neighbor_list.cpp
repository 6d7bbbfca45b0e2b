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
