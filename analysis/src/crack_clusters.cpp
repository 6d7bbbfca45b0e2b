// Clusters of touching micro-cracks and their null model (crack_clusters.hpp).
#include "sedrock/analysis/crack_clusters.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

namespace sedrock::analysis {

namespace {

// Union-find over grain ids, path halving.
struct Components {
  std::unordered_map<std::int64_t, std::int64_t> parent;
  std::int64_t find(std::int64_t x) {
    auto it = parent.try_emplace(x, x).first;
    while (it->second != x) {
      auto up = parent.find(it->second);
      it->second = up->second;  // halve the path
      x = it->second;
      it = parent.find(x);
    }
    return x;
  }
  void join(std::int64_t a, std::int64_t b) {
    const std::int64_t ra = find(a), rb = find(b);
    if (ra != rb) parent[ra] = rb;
  }
};

// A draw in [0, n) from 64 random bits without modulo bias (portable: not std's distributions).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t(0) - (~std::uint64_t(0) % n);
  for (;;) {
    const std::uint64_t v = rng();
    if (v < limit) return v % n;
  }
}

}  // namespace

long largest_crack_cluster(const std::vector<GrainPair>& cracks) {
  Components c;
  for (const auto& [a, b] : cracks) c.join(a, b);
  std::unordered_map<std::int64_t, long> size;
  long best = 0;
  for (const auto& [a, b] : cracks) best = std::max(best, ++size[c.find(a)]);
  return best;
}

std::vector<ClusterPoint> crack_cluster_curve(const std::vector<GrainPair>& cracks, const std::vector<double>& strains,
                                              const std::vector<GrainPair>& bonds, double step, int draws,
                                              std::uint64_t seed) {
  if (cracks.size() != strains.size()) throw std::invalid_argument("crack_cluster_curve: cracks and strains differ in length");
  if (bonds.size() < cracks.size()) throw std::invalid_argument("crack_cluster_curve: fewer bonds than cracks");
  if (!(step > 0 && step <= 1)) throw std::invalid_argument("crack_cluster_curve: step must lie in (0, 1]");
  if (draws < 1) throw std::invalid_argument("crack_cluster_curve: draws must be >= 1");
  std::vector<ClusterPoint> out;
  if (bonds.empty()) return out;
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> idx(bonds.size());
  const double nb = double(bonds.size());
  for (int k = 1;; ++k) {
    const double f = step * k;
    const auto n = static_cast<std::size_t>(std::llround(f * nb));
    if (n > cracks.size() || n == 0) {
      if (n == 0) continue;
      break;
    }
    ClusterPoint p;
    p.broken_fraction = double(n) / nb;
    p.cracks = long(n);
    p.strain = strains[n - 1];
    p.largest = largest_crack_cluster(std::vector<GrainPair>(cracks.begin(), cracks.begin() + long(n)));
    std::vector<long> null;
    for (int d = 0; d < draws; ++d) {
      // The first n of a partial Fisher-Yates shuffle: n distinct bonds, uniformly.
      for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
      std::vector<GrainPair> pick;
      pick.reserve(n);
      for (std::size_t i = 0; i < n; ++i) {
        std::swap(idx[i], idx[i + below(rng, idx.size() - i)]);
        pick.push_back(bonds[idx[i]]);
      }
      null.push_back(largest_crack_cluster(pick));
    }
    std::sort(null.begin(), null.end());
    const std::size_t m = null.size();
    p.null_median = m % 2 ? double(null[m / 2]) : 0.5 * double(null[m / 2 - 1] + null[m / 2]);
    p.null_max = null.back();
    out.push_back(p);
  }
  return out;
}

std::optional<std::size_t> coalescence_onset(const std::vector<ClusterPoint>& curve) {
  std::optional<std::size_t> onset;
  for (std::size_t i = curve.size(); i-- > 0;) {
    if (curve[i].largest > curve[i].null_max) onset = i;
    else break;
  }
  return onset;
}

}  // namespace sedrock::analysis
