// Unit tier: clusters of touching cracks (analysis/crack_clusters.hpp) on records whose clusters
// are known by hand, and the coalescence onset against its random-bond null.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "sedrock/analysis/crack_clusters.hpp"

using namespace sedrock::analysis;

TEST(CrackClusters, CracksSharingAGrainAreOneCluster) {
  EXPECT_EQ(largest_crack_cluster({}), 0);
  EXPECT_EQ(largest_crack_cluster({{1, 2}}), 1);
  // A chain 1-2-3-4 (three cracks through grains 2 and 3), a pair 10-11, 11-12, and a loner.
  EXPECT_EQ(largest_crack_cluster({{1, 2}, {10, 11}, {2, 3}, {20, 21}, {3, 4}, {11, 12}}), 3);
  // Joining the chain and the pair through grain 4-10 gives one cluster of six.
  EXPECT_EQ(largest_crack_cluster({{1, 2}, {10, 11}, {2, 3}, {20, 21}, {3, 4}, {11, 12}, {4, 10}}), 6);
}

namespace {
// The bonds of an n × n square lattice of grains (id = n·row + column), right and up neighbours.
std::vector<GrainPair> lattice(int n) {
  std::vector<GrainPair> b;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      if (c + 1 < n) b.emplace_back(n * r + c, n * r + c + 1);
      if (r + 1 < n) b.emplace_back(n * r + c, n * (r + 1) + c);
    }
  return b;
}
}  // namespace

TEST(CrackClusters, ACrackAlongALineCoalescesAtOnceRandomBondsNever) {
  const int n = 60;
  const auto bonds = lattice(n);  // 7,080 bonds
  // A macro-crack: the horizontal bonds of row 30, broken one after another from the left: one
  // cluster holding every crack.
  std::vector<GrainPair> line;
  std::vector<double> strain;
  for (int c = 0; c + 1 < n; ++c) {
    line.emplace_back(n * 30 + c, n * 30 + c + 1);
    strain.push_back(0.001 * c);
  }
  const auto curve = crack_cluster_curve(line, strain, bonds, 0.001, 20, 7);
  ASSERT_EQ(curve.size(), 8u);  // 0.1% ... 0.8% of 7,080 bonds: 7, 14, ... 57 of the 59 cracks
  for (const auto& p : curve) EXPECT_EQ(p.largest, p.cracks);
  EXPECT_EQ(curve[0].cracks, 7);
  EXPECT_DOUBLE_EQ(curve[2].strain, 0.001 * 20);  // the 21st crack's strain
  // Seven random bonds of 7,080 almost never form a cluster of seven: the onset is the first state.
  const auto on = coalescence_onset(curve);
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(*on, 0u);
  // Cracks that are themselves random bonds are no different from the null: no onset.
  std::vector<GrainPair> random_cracks;
  std::vector<double> s2;
  for (std::size_t k = 0; k < bonds.size(); k += 23) {  // 308 bonds spread evenly through the list
    random_cracks.push_back(bonds[k]);
    s2.push_back(double(k));
  }
  const auto c2 = crack_cluster_curve(random_cracks, s2, bonds, 0.005, 20, 7);
  ASSERT_FALSE(c2.empty());
  EXPECT_FALSE(coalescence_onset(c2).has_value());
  // The same seed gives the same draws.
  const auto c3 = crack_cluster_curve(random_cracks, s2, bonds, 0.005, 20, 7);
  for (std::size_t i = 0; i < c2.size(); ++i) EXPECT_EQ(c2[i].null_max, c3[i].null_max);
  EXPECT_THROW(crack_cluster_curve(line, {0.0}, bonds, 0.001, 20, 7), std::invalid_argument);
  EXPECT_THROW(crack_cluster_curve(line, strain, bonds, 0.0, 20, 7), std::invalid_argument);
  EXPECT_THROW(crack_cluster_curve(line, strain, {{1, 2}}, 0.001, 20, 7), std::invalid_argument);
}
