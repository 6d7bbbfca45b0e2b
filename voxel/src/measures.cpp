// Porosity, profiles, connected porosity (6-connected flood fills) and specific surface.
#include "sedrock/voxel/measures.hpp"

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {
void check_axis(int axis) {
  if (axis < 0 || axis > 2) throw InputError("axis must be 0 (x), 1 (y) or 2 (z)");
}
}  // namespace

double label_fraction(const LabelVolume& v, Label label) {
  if (v.labels.empty()) return 0;
  std::int64_t n = 0;
  const auto want = static_cast<std::uint8_t>(label);
  for (std::uint8_t x : v.labels) n += (x == want);
  return static_cast<double>(n) / static_cast<double>(v.labels.size());
}

double porosity(const LabelVolume& v) { return label_fraction(v, Label::pore); }

std::vector<double> porosity_profile(const LabelVolume& v, int axis) {
  check_axis(axis);
  const auto& d = v.lattice.dims;
  std::vector<double> pore(static_cast<std::size_t>(d[axis]), 0.0);
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i) {
        if (v.at(i, j, k) != 0) continue;
        const std::int64_t s = axis == 0 ? i : (axis == 1 ? j : k);
        pore[static_cast<std::size_t>(s)] += 1;
      }
  const double per_slice = static_cast<double>(v.lattice.count() / d[axis]);
  for (double& p : pore) p /= per_slice;
  return pore;
}

double connected_porosity(const LabelVolume& v, int axis) {
  check_axis(axis);
  const auto& d = v.lattice.dims;
  const std::int64_t n = v.lattice.count();
  if (n == 0) return 0;
  // mark bit 1: reached from the low face, bit 2: from the high face.
  std::vector<std::uint8_t> mark(static_cast<std::size_t>(n), 0);
  const std::int64_t stride[3] = {1, d[0], d[0] * d[1]};
  std::vector<std::uint32_t> stack;
  auto flood = [&](std::int64_t face_index, std::uint8_t bit) {
    stack.clear();
    for (std::int64_t k = 0; k < d[2]; ++k)
      for (std::int64_t j = 0; j < d[1]; ++j)
        for (std::int64_t i = 0; i < d[0]; ++i) {
          const std::int64_t c[3] = {i, j, k};
          if (c[axis] != face_index) continue;
          const std::size_t id = v.index(i, j, k);
          if (v.labels[id] == 0 && !(mark[id] & bit)) {
            mark[id] |= bit;
            stack.push_back(static_cast<std::uint32_t>(id));
          }
        }
    while (!stack.empty()) {
      const std::int64_t id = stack.back();
      stack.pop_back();
      const std::int64_t c[3] = {id % d[0], (id / d[0]) % d[1], id / (d[0] * d[1])};
      for (int a = 0; a < 3; ++a) {
        for (int s = -1; s <= 1; s += 2) {
          const std::int64_t q = c[a] + s;
          if (q < 0 || q >= d[a]) continue;
          const std::size_t nb = static_cast<std::size_t>(id + s * stride[a]);
          if (v.labels[nb] == 0 && !(mark[nb] & bit)) {
            mark[nb] |= bit;
            stack.push_back(static_cast<std::uint32_t>(nb));
          }
        }
      }
    }
  };
  flood(0, 1);
  flood(d[axis] - 1, 2);
  std::int64_t both = 0;
  for (std::uint8_t m : mark) both += (m == 3);
  return static_cast<double>(both) / static_cast<double>(n);
}

std::int64_t pore_solid_face_count(const LabelVolume& v) {
  const auto& d = v.lattice.dims;
  std::int64_t faces = 0;
  for (std::int64_t k = 0; k < d[2]; ++k)
    for (std::int64_t j = 0; j < d[1]; ++j)
      for (std::int64_t i = 0; i < d[0]; ++i) {
        const bool p = v.at(i, j, k) == 0;
        if (i + 1 < d[0]) faces += (p != (v.at(i + 1, j, k) == 0));
        if (j + 1 < d[1]) faces += (p != (v.at(i, j + 1, k) == 0));
        if (k + 1 < d[2]) faces += (p != (v.at(i, j, k + 1) == 0));
      }
  return faces;
}

double specific_surface_from_faces(std::int64_t faces, std::int64_t voxels, double h) {
  const double n = static_cast<double>(voxels);
  if (n == 0) return 0;
  return (2.0 / 3.0) * static_cast<double>(faces) * h * h / (n * h * h * h);
}

double specific_surface_per_m(const LabelVolume& v) {
  return specific_surface_from_faces(v.lattice.count() > 0 ? pore_solid_face_count(v) : 0, v.lattice.count(),
                                     v.lattice.voxel_m);
}

}  // namespace sedrock::voxel
