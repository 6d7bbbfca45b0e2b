// Box counting with offset minimisation and a least-squares slope.
#include "sedrock/voxel/box_count.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {
std::int64_t count_boxes(const BinaryImage& im, std::int64_t s, std::int64_t offset) {
  const auto& d = im.dims;
  std::array<std::int64_t, 3> o, nb;
  for (int a = 0; a < 3; ++a) {
    o[a] = d[a] > 1 ? offset : 0;
    const std::int64_t sa = d[a] > 1 ? s : 1;
    nb[a] = (d[a] + o[a] + sa - 1) / sa;
  }
  std::vector<std::uint8_t> hit(static_cast<std::size_t>(nb[0] * nb[1] * nb[2]), 0);
  const std::int64_t sx = d[0] > 1 ? s : 1, sy = d[1] > 1 ? s : 1, sz = d[2] > 1 ? s : 1;
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i) {
        if (!im.at(i, j, k)) continue;
        const std::int64_t bx = (i + o[0]) / sx, by = (j + o[1]) / sy, bz = (k + o[2]) / sz;
        hit[static_cast<std::size_t>((bz * nb[1] + by) * nb[0] + bx)] = 1;
      }
  std::int64_t n = 0;
  for (std::uint8_t h : hit) n += h;
  return n;
}
}  // namespace

BoxCountResult box_counting_dimension(const BinaryImage& im, const BoxCountOptions& opt) {
  const auto& d = im.dims;
  if (d[0] < 1 || d[1] < 1 || d[2] < 1 || im.occupied.size() != static_cast<std::size_t>(d[0] * d[1] * d[2])) {
    throw InputError("box counting: image dims do not match its data");
  }
  if (std::none_of(im.occupied.begin(), im.occupied.end(), [](std::uint8_t v) { return v != 0; })) {
    throw InputError("box counting: the set is empty");
  }
  if (opt.min_box < 1 || opt.offsets < 1) throw InputError("box counting: min_box and offsets must be >= 1");
  if (opt.factor < 2) throw InputError("box counting: the box size factor must be >= 2");
  std::int64_t smallest = std::numeric_limits<std::int64_t>::max();
  for (int a = 0; a < 3; ++a)
    if (d[a] > 1) smallest = std::min(smallest, d[a]);
  const std::int64_t max_box = opt.max_box > 0 ? opt.max_box : smallest / 4;
  BoxCountResult res;
  for (std::int64_t s = opt.min_box; s <= max_box; s *= opt.factor) {
    const std::int64_t m = std::min<std::int64_t>(opt.offsets, s);
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    for (std::int64_t k = 0; k < m; ++k) best = std::min(best, count_boxes(im, s, k * s / m));
    res.box_sizes.push_back(s);
    res.counts.push_back(static_cast<double>(best));
  }
  if (res.box_sizes.size() < 2) throw InputError("box counting: fewer than two box sizes in the range");
  // Least squares: y = log N, x = log(1/s).
  const double n = static_cast<double>(res.box_sizes.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < res.box_sizes.size(); ++i) {
    const double x = -std::log(static_cast<double>(res.box_sizes[i])), y = std::log(res.counts[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y; syy += y * y;
  }
  const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
  res.dimension = cxy / vx;
  res.intercept = (sy - res.dimension * sx) / n;
  res.r_squared = vy > 0 ? cxy * cxy / (vx * vy) : 1.0;
  return res;
}

}  // namespace sedrock::voxel
