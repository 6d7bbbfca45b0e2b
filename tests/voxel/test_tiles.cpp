// Tiles (voxel/tiles.hpp): the measures gathered over tiles equal the whole image's, to the bit,
// for random images near the percolation threshold (where connectivity runs through many tiles)
// and every kind of tiling; the two-pass k-th smallest equals std::nth_element.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/tiles.hpp"

using namespace sedrock::voxel;

namespace {

LabelVolume random_volume(std::array<std::int64_t, 3> dims, double pore, std::uint64_t seed) {
  LabelVolume v;
  v.lattice.dims = dims;
  v.lattice.voxel_m = 5e-6;
  v.lattice.origin_m = {1e-3, 2e-3, 3e-3};
  v.labels.resize(static_cast<std::size_t>(v.lattice.count()));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (auto& l : v.labels) l = u(rng) < pore ? 0 : static_cast<std::uint8_t>(1 + (rng() % 3));
  return v;
}

LabelVolume cut(const LabelVolume& whole, const VoxelLattice& tile) {
  LabelVolume t;
  t.lattice = tile;
  t.labels.resize(static_cast<std::size_t>(tile.count()));
  for (std::int64_t k = 0; k < tile.dims[2]; ++k)
    for (std::int64_t j = 0; j < tile.dims[1]; ++j)
      for (std::int64_t i = 0; i < tile.dims[0]; ++i)
        t.labels[t.index(i, j, k)] = whole.at(tile.first[0] + i, tile.first[1] + j, tile.first[2] + k);
  return t;
}

}  // namespace

TEST(Tiles, PlansCoverTheImageWithWholeBlocks) {
  VoxelLattice l;
  l.dims = {70, 50, 41};
  l.voxel_m = 1e-6;
  const TilePlan one = plan_tiles(l, l.count());
  EXPECT_EQ(one.tiles(), 1);
  const TilePlan slabs = plan_tiles(l, 70 * 50 * 20);
  EXPECT_EQ(slabs.tile_dims[0], 70);
  EXPECT_EQ(slabs.tile_dims[1], 50);
  EXPECT_EQ(slabs.tile_dims[2], 16);  // whole layers, a multiple of 8 thick
  EXPECT_EQ(slabs.counts[2], 3);
  const TilePlan cubes = plan_tiles(l, 3000);
  EXPECT_EQ(cubes.tile_dims[0], 8);  // 14^3 > 3000 > 8^3: blocks of 8
  std::int64_t covered = 0;
  for (std::int64_t t = 0; t < cubes.tiles(); ++t) {
    const VoxelLattice tl = tile_lattice(l, cubes, t);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(tl.first[a] % 8, 0);
    EXPECT_LE(tl.count(), 3000);
    covered += tl.count();
  }
  EXPECT_EQ(covered, l.count());
  EXPECT_THROW(plan_tiles(l, 511), InputError);
}

TEST(Tiles, TileCentresAreTheWholeImagesToTheBit) {
  VoxelLattice l;
  l.dims = {37, 29, 23};
  l.voxel_m = 3.3e-6;
  l.origin_m = {0.0013, -0.0021, 0.0047};
  const TilePlan p = plan_tiles(l, 1000);
  for (std::int64_t t = 0; t < p.tiles(); ++t) {
    const VoxelLattice tl = tile_lattice(l, p, t);
    for (int a = 0; a < 3; ++a)
      for (std::int64_t i = 0; i < tl.dims[a]; ++i) ASSERT_EQ(tl.centre_m(a, i), l.centre_m(a, tl.first[a] + i));
    const Box3 b = tl.covered_box();
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(b.lo_m[a], l.origin_m[a] + static_cast<double>(tl.first[a]) * l.voxel_m);
    }
  }
}

// The pore phase percolates (6-connected sites of the cubic lattice) at 0.3116: at porosities
// 0.25–0.35 the clusters span a few tiles and join only through others.
TEST(Tiles, MeasuresOverTilesEqualTheWholeImage) {
  int cases = 0;
  for (const double pore : {0.25, 0.31, 0.35, 0.6}) {
    const LabelVolume whole = random_volume({45, 38, 33}, pore, 17 + static_cast<std::uint64_t>(pore * 100));
    for (const std::int64_t cap : {std::int64_t{45 * 38 * 33}, std::int64_t{45 * 38 * 8}, std::int64_t{4096},
                                   std::int64_t{512}}) {
      const TilePlan plan = plan_tiles(whole.lattice, cap);
      TiledMeasures m(whole.lattice, plan);
      for (std::int64_t t = 0; t < plan.tiles(); ++t) m.add(t, cut(whole, tile_lattice(whole.lattice, plan, t)));
      SCOPED_TRACE("pore " + std::to_string(pore) + ", tiles " + std::to_string(plan.tiles()));
      EXPECT_EQ(m.porosity(), porosity(whole));
      for (Label l : {Label::grain, Label::cement, Label::clay}) EXPECT_EQ(m.label_fraction(l), label_fraction(whole, l));
      EXPECT_EQ(m.pore_solid_face_count(), pore_solid_face_count(whole));
      EXPECT_EQ(m.specific_surface_per_m(), specific_surface_per_m(whole));
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(m.porosity_profile(a), porosity_profile(whole, a));
        EXPECT_EQ(m.connected_porosity(a), connected_porosity(whole, a)) << "axis " << a;
      }
      ++cases;
    }
  }
  EXPECT_EQ(cases, 16);
  // The test would catch a join missed across a face: near the threshold some axis connects.
  const LabelVolume w = random_volume({45, 38, 33}, 0.35, 52);
  EXPECT_GT(connected_porosity(w, 2), 0.0);
}

TEST(Tiles, AddingATileBeforeItsLowerNeighbourIsRefused) {
  const LabelVolume whole = random_volume({16, 8, 8}, 0.4, 3);
  const TilePlan plan = plan_tiles(whole.lattice, 512);
  ASSERT_EQ(plan.tiles(), 2);
  TiledMeasures m(whole.lattice, plan);
  EXPECT_THROW(m.add(1, cut(whole, tile_lattice(whole.lattice, plan, 1))), InputError);
}

TEST(Tiles, KthSmallestInTwoPassesIsNthElement) {
  std::mt19937_64 rng(5);
  std::lognormal_distribution<double> d(0, 3);
  std::vector<double> v(20000);
  for (auto& x : v) x = d(rng);
  for (int i = 0; i < 3000; ++i) v[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i + 5000)];  // ties
  v.push_back(0.0);
  for (const std::int64_t k : {std::int64_t{1}, std::int64_t{2}, std::int64_t{777}, std::int64_t{10001},
                               static_cast<std::int64_t>(v.size())}) {
    KthSmallest s;
    for (double x : v) s.offer(x);
    ASSERT_TRUE(s.choose(k));
    for (double x : v) s.offer(x);
    std::vector<double> sorted = v;
    std::nth_element(sorted.begin(), sorted.begin() + (k - 1), sorted.end());
    EXPECT_EQ(s.result(), sorted[static_cast<std::size_t>(k - 1)]) << k;
  }
  KthSmallest s;
  s.offer(1.0);
  EXPECT_FALSE(s.choose(2));
  EXPECT_THROW(s.offer(-1.0), InputError);
}

// Equal values ordered by their tie index (the clay's voxel index): the k-th (value, tie) pair is
// the lexicographic k-th, whatever order the pairs are offered in.
TEST(Tiles, KthSmallestOrdersEqualValuesByTheirTie) {
  std::vector<std::pair<double, std::int64_t>> v;
  for (std::int64_t i = 0; i < 5000; ++i) v.emplace_back(static_cast<double>(i % 7) + 0.5, (i * 7919) % 5000);
  std::mt19937_64 rng(3);
  std::shuffle(v.begin(), v.end(), rng);
  std::vector<std::pair<double, std::int64_t>> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (const std::int64_t k : {std::int64_t{1}, std::int64_t{714}, std::int64_t{715}, std::int64_t{2500}, std::int64_t{5000}}) {
    KthSmallest s;
    for (const auto& [x, t] : v) s.offer(x, t);
    ASSERT_TRUE(s.choose(k));
    std::shuffle(v.begin(), v.end(), rng);
    for (const auto& [x, t] : v) s.offer(x, t);
    EXPECT_EQ(s.result(), sorted[static_cast<std::size_t>(k - 1)].first) << k;
    EXPECT_EQ(s.result_tie(), sorted[static_cast<std::size_t>(k - 1)].second) << k;
  }
}

// A tiling for work with a halo: every window (tile grown by the halo, within the image) fits the
// bound, the tiles cover the image, and a bound that not even a block with its halo fits is refused.
TEST(Tiles, PlanWithHaloKeepsEveryWindowInTheBound) {
  const VoxelLattice whole = make_lattice(box_from_region({0, 1e-3, 0, 0.8e-3, 0, 0.3e-3}), 5e-6);  // 200 x 160 x 60
  for (const std::int64_t cap : {std::int64_t{1500000}, std::int64_t{600000}, std::int64_t{250000}}) {
    const TilePlan plan = plan_tiles_with_halo(whole, cap, 16);
    SCOPED_TRACE(cap);
    EXPECT_GT(plan.tiles(), 1);
    std::int64_t covered = 0;
    for (std::int64_t t = 0; t < plan.tiles(); ++t) {
      const IndexBox core = index_box(tile_lattice(whole, plan, t));
      covered += core.count();
      EXPECT_LE(grow_within(core, 16, whole).count(), cap);
    }
    EXPECT_EQ(covered, whole.count());
  }
  EXPECT_EQ(plan_tiles_with_halo(whole, whole.count(), 16).tiles(), 1);
  EXPECT_THROW(plan_tiles_with_halo(whole, 39 * 39 * 39, 16), InputError);  // an 8³ block and its halo: 40³
}
