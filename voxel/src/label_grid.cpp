// LabelGrid: the OpenVDB Int32Grid behind the label image, block access, dense copies, .vdb I/O.
// The only translation unit of the library that includes OpenVDB.
#include "sedrock/voxel/label_grid.hpp"

#include <openvdb/openvdb.h>
#include <openvdb/io/File.h>

#include <tbb/parallel_for.h>

#include <cstdio>
#include <mutex>

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {
std::once_flag g_vdb_init;
void init_vdb() { std::call_once(g_vdb_init, [] { openvdb::initialize(); }); }

// In memory the labels live in a uint8 tree (1 byte per voxel of a mixed block, a quarter of an
// Int32 tree); the .vdb file holds the Int32Grid the file format asks for, converted on write/read.
using LabelTree = openvdb::tree::Tree4<std::uint8_t, 5, 4, 3>::Type;
using LabelVdbGrid = openvdb::Grid<LabelTree>;
using Int32Leaf = LabelTree::LeafNodeType;  // (name kept: the block leaf type)
static_assert(Int32Leaf::DIM == kBlockDim, "blocks must be OpenVDB leaf nodes");

openvdb::Int32Grid::Ptr to_int32(const LabelVdbGrid& g) {
  auto out = openvdb::Int32Grid::create(0);
  auto& tree = out->tree();
  for (auto it = g.tree().cbeginValueOn(); it; ++it) {
    if (it.isVoxelValue()) continue;
    tree.addTile(it.getLevel(), it.getCoord(), int(*it), true);
  }
  for (auto leaf = g.tree().cbeginLeaf(); leaf; ++leaf) {
    auto* l = new openvdb::Int32Grid::TreeType::LeafNodeType(leaf->origin(), 0, false);
    for (auto v = leaf->cbeginValueOn(); v; ++v) l->setValueOn(v.pos(), int(*v));
    tree.addLeaf(l);
  }
  return out;
}

LabelVdbGrid::Ptr from_int32(const openvdb::Int32Grid& g) {
  auto out = LabelVdbGrid::create(0);
  auto& tree = out->tree();
  for (auto it = g.tree().cbeginValueOn(); it; ++it) {
    if (it.isVoxelValue()) continue;
    tree.addTile(it.getLevel(), it.getCoord(), static_cast<std::uint8_t>(*it), true);
  }
  for (auto leaf = g.tree().cbeginLeaf(); leaf; ++leaf) {
    auto* l = new Int32Leaf(leaf->origin(), 0, false);
    for (auto v = leaf->cbeginValueOn(); v; ++v) l->setValueOn(v.pos(), static_cast<std::uint8_t>(*v));
    tree.addLeaf(l);
  }
  return out;
}
}  // namespace

struct LabelGrid::Impl {
  LabelVdbGrid::Ptr grid;
};

LabelGrid::LabelGrid(const VoxelLattice& lattice) : lattice_(lattice), impl_(std::make_unique<Impl>()) {
  init_vdb();
  impl_->grid = LabelVdbGrid::create(0);
  impl_->grid->setName("labels");
}
LabelGrid::~LabelGrid() = default;
LabelGrid::LabelGrid(LabelGrid&&) noexcept = default;
LabelGrid& LabelGrid::operator=(LabelGrid&&) noexcept = default;
LabelGrid::LabelGrid(const LabelGrid& other) : lattice_(other.lattice_), impl_(std::make_unique<Impl>()) {
  impl_->grid = other.impl_->grid->deepCopy();
}
LabelGrid& LabelGrid::operator=(const LabelGrid& other) {
  if (this != &other) {
    lattice_ = other.lattice_;
    impl_->grid = other.impl_->grid->deepCopy();
  }
  return *this;
}

std::array<std::int64_t, 3> LabelGrid::block_dims() const {
  std::array<std::int64_t, 3> b;
  for (int a = 0; a < 3; ++a) b[a] = (lattice_.dims[a] + kBlockDim - 1) / kBlockDim;
  return b;
}

static bool inside(const VoxelLattice& l, std::int64_t i, std::int64_t j, std::int64_t k) {
  return i >= 0 && j >= 0 && k >= 0 && i < l.dims[0] && j < l.dims[1] && k < l.dims[2];
}

Label LabelGrid::get(std::int64_t i, std::int64_t j, std::int64_t k) const {
  if (!inside(lattice_, i, j, k)) return Label::pore;
  const auto v = impl_->grid->tree().getValue(openvdb::Coord(int(i), int(j), int(k)));
  return static_cast<Label>(v);
}

void LabelGrid::set(std::int64_t i, std::int64_t j, std::int64_t k, Label label) {
  if (!inside(lattice_, i, j, k)) return;
  const openvdb::Coord c{int(i), int(j), int(k)};
  const int v = static_cast<int>(label);
  if (v == 0) {
    impl_->grid->tree().setValueOff(c, 0);
  } else {
    impl_->grid->tree().setValueOn(c, static_cast<std::uint8_t>(v));
  }
}

void LabelGrid::read_block(std::int64_t bx, std::int64_t by, std::int64_t bz, std::uint8_t* out) const {
  const openvdb::Coord origin(int(bx * kBlockDim), int(by * kBlockDim), int(bz * kBlockDim));
  const auto& tree = impl_->grid->constTree();
  if (const Int32Leaf* leaf = tree.probeConstLeaf(origin)) {
    for (int x = 0; x < kBlockDim; ++x)
      for (int y = 0; y < kBlockDim; ++y)
        for (int z = 0; z < kBlockDim; ++z) {
          const openvdb::Index off = Int32Leaf::coordToOffset(origin.offsetBy(x, y, z));
          out[block_local_index(x, y, z)] = static_cast<std::uint8_t>(leaf->getValue(off));
        }
    return;
  }
  const auto v = static_cast<std::uint8_t>(tree.getValue(origin));
  std::fill(out, out + kBlockVoxels, v);
}

void LabelGrid::write_block(std::int64_t bx, std::int64_t by, std::int64_t bz, const std::uint8_t* labels) {
  const openvdb::Coord origin(int(bx * kBlockDim), int(by * kBlockDim), int(bz * kBlockDim));
  auto& tree = impl_->grid->tree();
  // Mask voxels outside the lattice to pore, then test for uniformity.
  std::uint8_t buf[kBlockVoxels];
  bool uniform = true;
  for (int z = 0; z < kBlockDim; ++z)
    for (int y = 0; y < kBlockDim; ++y)
      for (int x = 0; x < kBlockDim; ++x) {
        const int li = block_local_index(x, y, z);
        buf[li] = inside(lattice_, bx * kBlockDim + x, by * kBlockDim + y, bz * kBlockDim + z) ? labels[li] : 0;
        uniform = uniform && buf[li] == buf[0];
      }
  if (uniform) {
    if (buf[0] == 0 && !tree.probeConstLeaf(origin) && tree.getValue(origin) == 0) return;
    tree.addTile(1, origin, buf[0], buf[0] != 0);
    return;
  }
  auto* leaf = new Int32Leaf(origin, 0, false);
  for (int x = 0; x < kBlockDim; ++x)
    for (int y = 0; y < kBlockDim; ++y)
      for (int z = 0; z < kBlockDim; ++z) {
        const std::uint8_t v = buf[block_local_index(x, y, z)];
        const openvdb::Index off = Int32Leaf::coordToOffset(origin.offsetBy(x, y, z));
        if (v != 0) leaf->setValueOn(off, v);
      }
  tree.addLeaf(leaf);
}

void LabelGrid::update_blocks(const BlockFn& fn) {
  const auto bd = block_dims();
  const std::int64_t nblocks = bd[0] * bd[1] * bd[2];
  constexpr std::int64_t kChunk = 16384;
  struct Result {
    std::unique_ptr<Int32Leaf> leaf;
    bool changed = false;
    bool uniform = false;
    int tile_value = 0;
  };
  std::vector<Result> results;
  auto& tree = impl_->grid->tree();
  for (std::int64_t first = 0; first < nblocks; first += kChunk) {
    const std::int64_t n = std::min(kChunk, nblocks - first);
    results.clear();
    results.resize(static_cast<std::size_t>(n));
    tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, n, 16), [&](const tbb::blocked_range<std::int64_t>& r) {
      std::uint8_t buf[kBlockVoxels];
      for (std::int64_t t = r.begin(); t != r.end(); ++t) {
        const std::int64_t b = first + t;
        const std::int64_t bx = b % bd[0], by = (b / bd[0]) % bd[1], bz = b / (bd[0] * bd[1]);
        read_block(bx, by, bz, buf);
        Result& res = results[static_cast<std::size_t>(t)];
        if (!fn(bx, by, bz, buf)) continue;
        res.changed = true;
        const openvdb::Coord origin(int(bx * kBlockDim), int(by * kBlockDim), int(bz * kBlockDim));
        bool uniform = true;
        for (int z = 0; z < kBlockDim; ++z)
          for (int y = 0; y < kBlockDim; ++y)
            for (int x = 0; x < kBlockDim; ++x) {
              const int li = block_local_index(x, y, z);
              if (!inside(lattice_, bx * kBlockDim + x, by * kBlockDim + y, bz * kBlockDim + z)) buf[li] = 0;
              uniform = uniform && buf[li] == buf[0];
            }
        if (uniform) {
          res.uniform = true;
          res.tile_value = buf[0];
          continue;
        }
        res.leaf = std::make_unique<Int32Leaf>(origin, 0, false);
        for (int x = 0; x < kBlockDim; ++x)
          for (int y = 0; y < kBlockDim; ++y)
            for (int z = 0; z < kBlockDim; ++z) {
              const std::uint8_t v = buf[block_local_index(x, y, z)];
              if (v != 0) res.leaf->setValueOn(Int32Leaf::coordToOffset(origin.offsetBy(x, y, z)), v);
            }
      }
    });
    for (std::int64_t t = 0; t < n; ++t) {
      Result& res = results[static_cast<std::size_t>(t)];
      if (!res.changed) continue;
      const std::int64_t b = first + t;
      const std::int64_t bx = b % bd[0], by = (b / bd[0]) % bd[1], bz = b / (bd[0] * bd[1]);
      const openvdb::Coord origin(int(bx * kBlockDim), int(by * kBlockDim), int(bz * kBlockDim));
      if (res.uniform) {
        if (res.tile_value == 0 && !tree.probeConstLeaf(origin) && tree.getValue(origin) == 0) continue;
        tree.addTile(1, origin, static_cast<std::uint8_t>(res.tile_value), res.tile_value != 0);
      } else {
        tree.addLeaf(res.leaf.release());
      }
    }
  }
}

void LabelGrid::visit_blocks(const BlockVisitFn& fn) const {
  const auto bd = block_dims();
  const std::int64_t nblocks = bd[0] * bd[1] * bd[2];
  tbb::parallel_for(tbb::blocked_range<std::int64_t>(0, nblocks, 16), [&](const tbb::blocked_range<std::int64_t>& r) {
    std::uint8_t buf[kBlockVoxels];
    for (std::int64_t b = r.begin(); b != r.end(); ++b) {
      const std::int64_t bx = b % bd[0], by = (b / bd[0]) % bd[1], bz = b / (bd[0] * bd[1]);
      read_block(bx, by, bz, buf);
      fn(bx, by, bz, buf);
    }
  });
}

std::array<std::int64_t, 4> LabelGrid::label_counts() const {
  std::array<std::int64_t, 4> counts{0, 0, 0, 0};
  const auto bd = block_dims();
  std::uint8_t buf[kBlockVoxels];
  for (std::int64_t bz = 0; bz < bd[2]; ++bz)
    for (std::int64_t by = 0; by < bd[1]; ++by)
      for (std::int64_t bx = 0; bx < bd[0]; ++bx) {
        read_block(bx, by, bz, buf);
        for (int z = 0; z < kBlockDim; ++z)
          for (int y = 0; y < kBlockDim; ++y)
            for (int x = 0; x < kBlockDim; ++x) {
              if (!inside(lattice_, bx * kBlockDim + x, by * kBlockDim + y, bz * kBlockDim + z)) continue;
              const std::uint8_t v = buf[block_local_index(x, y, z)];
              if (v < 4) ++counts[v];
            }
      }
  return counts;
}

LabelVolume LabelGrid::to_volume() const {
  LabelVolume vol;
  vol.lattice = lattice_;
  vol.labels.assign(static_cast<std::size_t>(lattice_.count()), 0);
  const auto bd = block_dims();
  std::uint8_t buf[kBlockVoxels];
  for (std::int64_t bz = 0; bz < bd[2]; ++bz)
    for (std::int64_t by = 0; by < bd[1]; ++by)
      for (std::int64_t bx = 0; bx < bd[0]; ++bx) {
        read_block(bx, by, bz, buf);
        for (int z = 0; z < kBlockDim; ++z)
          for (int y = 0; y < kBlockDim; ++y)
            for (int x = 0; x < kBlockDim; ++x) {
              const std::int64_t i = bx * kBlockDim + x, j = by * kBlockDim + y, k = bz * kBlockDim + z;
              if (inside(lattice_, i, j, k)) vol.labels[vol.index(i, j, k)] = buf[block_local_index(x, y, z)];
            }
      }
  return vol;
}

LabelGrid grid_from_volume(const LabelVolume& volume) {
  LabelGrid grid(volume.lattice);
  const auto bd = grid.block_dims();
  const auto& l = volume.lattice;
  std::uint8_t buf[kBlockVoxels];
  for (std::int64_t bz = 0; bz < bd[2]; ++bz)
    for (std::int64_t by = 0; by < bd[1]; ++by)
      for (std::int64_t bx = 0; bx < bd[0]; ++bx) {
        for (int z = 0; z < kBlockDim; ++z)
          for (int y = 0; y < kBlockDim; ++y)
            for (int x = 0; x < kBlockDim; ++x) {
              const std::int64_t i = bx * kBlockDim + x, j = by * kBlockDim + y, k = bz * kBlockDim + z;
              buf[block_local_index(x, y, z)] = inside(l, i, j, k) ? volume.at(i, j, k) : 0;
            }
        grid.write_block(bx, by, bz, buf);
      }
  return grid;
}

std::size_t LabelGrid::memory_bytes() const { return impl_->grid->memUsage(); }

void LabelGrid::write_vdb(const std::string& path) const {
  init_vdb();
  openvdb::Int32Grid::Ptr out = to_int32(*impl_->grid);
  out->setName("labels");
  const double h = lattice_.voxel_m;
  // The transform is in millimetres: OpenVDB rejects maps whose determinant is below ~1e-15 as
  // singular, which metres would hit for voxels under 10 µm (5 µm → 1.25e-16).
  const double mm = 1e3;
  auto xform = openvdb::math::Transform::createLinearTransform(h * mm);
  xform->postTranslate(openvdb::Vec3d((lattice_.origin_m[0] + 0.5 * h) * mm, (lattice_.origin_m[1] + 0.5 * h) * mm,
                                      (lattice_.origin_m[2] + 0.5 * h) * mm));
  out->setTransform(xform);
  out->setGridClass(openvdb::GRID_UNKNOWN);
  out->insertMeta("sedrock_voxel_size_m", openvdb::DoubleMetadata(h));
  out->insertMeta("sedrock_origin_m", openvdb::Vec3DMetadata(openvdb::Vec3d(
                                          lattice_.origin_m[0], lattice_.origin_m[1], lattice_.origin_m[2])));
  out->insertMeta("sedrock_dims", openvdb::Vec3IMetadata(openvdb::Vec3i(
                                      int(lattice_.dims[0]), int(lattice_.dims[1]), int(lattice_.dims[2]))));
  out->insertMeta("sedrock_transform_unit", openvdb::StringMetadata("mm"));
  out->insertMeta("sedrock_labels", openvdb::StringMetadata("0 pore, 1 grain, 2 cement, 3 clay"));
  const std::string tmp = path + ".tmp";
  try {
    openvdb::io::File file(tmp);
    openvdb::GridPtrVec grids{out};
    file.write(grids);
    file.close();
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    throw IoError("cannot write " + path + ": " + e.what());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoError("cannot rename " + tmp + " to " + path);
  }
}

LabelGrid LabelGrid::read_vdb(const std::string& path) {
  init_vdb();
  openvdb::GridBase::Ptr base;
  try {
    openvdb::io::File file(path);
    file.open();
    base = file.readGrid("labels");
    file.close();
  } catch (const std::exception& e) {
    throw IoError("cannot read grid 'labels' from " + path + ": " + e.what());
  }
  auto grid = openvdb::gridPtrCast<openvdb::Int32Grid>(base);
  if (!grid) throw IoError(path + ": grid 'labels' is not an Int32Grid");
  VoxelLattice lat;
  try {
    lat.voxel_m = grid->metaValue<double>("sedrock_voxel_size_m");
    const auto o = grid->metaValue<openvdb::Vec3d>("sedrock_origin_m");
    const auto d = grid->metaValue<openvdb::Vec3i>("sedrock_dims");
    for (int a = 0; a < 3; ++a) {
      lat.origin_m[a] = o[a];
      lat.dims[a] = d[a];
    }
  } catch (const std::exception& e) {
    throw IoError(path + ": missing sedrock lattice metadata: " + e.what());
  }
  LabelGrid g(lat);
  g.impl_->grid = from_int32(*grid);
  g.impl_->grid->setName("labels");
  return g;
}

}  // namespace sedrock::voxel
