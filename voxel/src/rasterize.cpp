// Grains to voxels, block by block: each 8³ block tests its voxel centres against the few spheres
// whose bounding box meets it.
#include "sedrock/voxel/rasterize.hpp"

#include "sedrock/voxel/errors.hpp"
#include "sedrock/voxel/sphere_index.hpp"

namespace sedrock::voxel {

LabelGrid rasterize_spheres(const std::vector<Sphere>& spheres, const VoxelLattice& lattice) {
  validate_spheres(spheres);
  if (lattice.count() <= 0) throw InputError("rasterize: empty lattice");
  LabelGrid grid(lattice);
  if (spheres.empty()) return grid;
  const double rmax = max_radius_m(spheres);
  const SphereIndex index(spheres, 2 * rmax);
  const double h = lattice.voxel_m;
  grid.update_blocks([&](std::int64_t bx, std::int64_t by, std::int64_t bz, std::uint8_t* labels) {
    const std::int64_t i0 = bx * kBlockDim, j0 = by * kBlockDim, k0 = bz * kBlockDim;
    std::array<double, 3> lo{lattice.centre_m(0, i0), lattice.centre_m(1, j0), lattice.centre_m(2, k0)};
    std::array<double, 3> hi{lo[0] + (kBlockDim - 1) * h, lo[1] + (kBlockDim - 1) * h, lo[2] + (kBlockDim - 1) * h};
    thread_local std::vector<std::uint32_t> cand, hits;
    cand.clear();
    hits.clear();
    index.candidates_in_box({lo[0] - rmax, lo[1] - rmax, lo[2] - rmax}, {hi[0] + rmax, hi[1] + rmax, hi[2] + rmax},
                            cand);
    // Keep spheres that reach the box of voxel centres (exact box–sphere distance).
    for (std::uint32_t s : cand) {
      const Sphere& sp = spheres[s];
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double c = sp.centre_m[a];
        const double e = c < lo[a] ? lo[a] - c : (c > hi[a] ? c - hi[a] : 0.0);
        d2 += e * e;
      }
      if (d2 <= sp.radius_m * sp.radius_m) hits.push_back(s);
    }
    bool changed = false;
    for (int z = 0; z < kBlockDim; ++z) {
      const double pz = lattice.centre_m(2, k0 + z);
      for (int y = 0; y < kBlockDim; ++y) {
        const double py = lattice.centre_m(1, j0 + y);
        for (int x = 0; x < kBlockDim; ++x) {
          const double px = lattice.centre_m(0, i0 + x);
          std::uint8_t v = static_cast<std::uint8_t>(Label::pore);
          for (std::uint32_t s : hits) {
            const Sphere& sp = spheres[s];
            const double dx = px - sp.centre_m[0], dy = py - sp.centre_m[1], dz = pz - sp.centre_m[2];
            if (dx * dx + dy * dy + dz * dz <= sp.radius_m * sp.radius_m) {
              v = static_cast<std::uint8_t>(Label::grain);
              break;
            }
          }
          std::uint8_t& out = labels[block_local_index(x, y, z)];
          if (out != v) {
            out = v;
            changed = true;
          }
        }
      }
    }
    return changed;
  });
  return grid;
}

}  // namespace sedrock::voxel
