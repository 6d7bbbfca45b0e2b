// Cell-grid construction of the Verlet list and the carrying of tangential histories by tag.
// NeighborList::build runs the steps below in order: wrap periodic positions, gather the live
// histories by tag, bin into a cell grid, optionally sort the particles by cell, index the bonds,
// then list the rows on the threads and join the blocks in row order.
#include "sedrock/dem/neighbor_list.hpp"

#include "sedrock/dem/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <omp.h>

namespace sedrock::dem {

namespace {

template <class T>
void apply_perm(std::vector<T>& a, const std::vector<int>& perm) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < perm.size(); ++k) b[k] = a[std::size_t(perm[k])];
  a.swap(b);
}

struct HistoryEntry {
  int partner_tag;
  Vec3 shear;  // oriented from the lower tag to the higher tag
};

/// 0. Periodic axes: every centre back into [lo, lo + len).
void wrap_into_period(Particles& p, const Periodicity& per) {
  if (!per.any()) return;
  const int n = int(p.size());
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      if (per.on[std::size_t(a)]) {
        double& x = p.x[std::size_t(i)][a];
        const double lo_a = per.lo[std::size_t(a)], len = per.len[std::size_t(a)];
        x = lo_a + std::fmod(x - lo_a, len);
        if (x < lo_a) x += len;
        if (x >= lo_a + len) x = lo_a;  // fmod of a value a hair below len, plus len, rounds up
      }
}

/// 1. The live tangential histories of the old list, by the lower tag of each pair (CSR).
struct CarriedHistories {
  std::vector<int> start;  // size N + 1
  std::vector<HistoryEntry> entries;
  /// The history of the pair of tags (ti, tj), oriented from ti to tj; zero if none.
  Vec3 find(int ti, int tj) const {
    if (entries.empty()) return Vec3::Zero();
    const int a = std::min(ti, tj), b = std::max(ti, tj);
    for (int e = start[std::size_t(a)]; e < start[std::size_t(a) + 1]; ++e)
      if (entries[std::size_t(e)].partner_tag == b)
        return ti < tj ? entries[std::size_t(e)].shear : Vec3(-entries[std::size_t(e)].shear);
    return Vec3::Zero();
  }
};

CarriedHistories gather_histories(const NeighborList& list, const Particles& p) {
  const int n = int(p.size());
  CarriedHistories h;
  h.start.assign(std::size_t(n) + 1, 0);
  const auto& offsets = list.offsets;
  if (!(offsets.size() == std::size_t(n) + 1 && list.touching.size() == list.shear.size())) return h;
  for (int i = 0; i < n; ++i)
    for (int k = offsets[i]; k < offsets[i + 1]; ++k)
      if (list.touching[std::size_t(k)] == pair_kind::Contact && list.shear[std::size_t(k)].squaredNorm() > 0) {
        const int ta = p.tag[std::size_t(i)], tb = p.tag[std::size_t(list.partners[std::size_t(k)])];
        ++h.start[std::size_t(std::min(ta, tb)) + 1];
      }
  for (int i = 0; i < n; ++i) h.start[std::size_t(i) + 1] += h.start[std::size_t(i)];
  h.entries.resize(std::size_t(h.start[std::size_t(n)]));
  std::vector<int> fill(h.start.begin(), h.start.end() - 1);
  for (int i = 0; i < n; ++i)
    for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
      const Vec3& s = list.shear[std::size_t(k)];
      if (list.touching[std::size_t(k)] == pair_kind::Contact && s.squaredNorm() > 0) {
        const int ta = p.tag[std::size_t(i)], tb = p.tag[std::size_t(list.partners[std::size_t(k)])];
        const int lo = std::min(ta, tb), hi = std::max(ta, tb);
        h.entries[std::size_t(fill[std::size_t(lo)]++)] = HistoryEntry{hi, ta < tb ? s : Vec3(-s)};
      }
    }
  return h;
}

/// 2. The cell grid over the particles' bounding box; cell size = the largest contact range
/// 2 Rmax + skin (a periodic axis: its period divided into whole cells).
struct CellGrid {
  Vec3 lo;
  int nc[3];
  double hc[3];  // cell size per axis
  int ncells = 0;
  int index(const Vec3& x) const {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      const double q = (x[a] - lo[a]) / hc[a];
      c[a] = q >= 0 ? int(std::min(q, double(nc[a] - 1))) : 0;
    }
    return (c[2] * nc[1] + c[1]) * nc[0] + c[0];
  }
};

CellGrid make_cell_grid(const Particles& p, int dimension, double skin, const Periodicity& per) {
  const int n = int(p.size());
  double rmax = 0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < n; ++i) {
    rmax = std::max(rmax, p.r[std::size_t(i)]);
    lo = lo.cwiseMin(p.x[std::size_t(i)]);
    hi = hi.cwiseMax(p.x[std::size_t(i)]);
  }
  double h = 2 * rmax + skin;
  if (!(h > 0) || !std::isfinite(h) || !lo.allFinite() || !hi.allFinite())
    throw SimulationError("neighbour list: grain positions or the cell size 2 Rmax + skin = " + format_g(h) +
                          " are not finite");
  CellGrid g;
  for (int a = 0; a < 3; ++a)
    if (per.on[std::size_t(a)]) {
      lo[a] = per.lo[std::size_t(a)];
      const double cells = std::floor(per.len[std::size_t(a)] / h);
      if (!(cells >= 3))
        throw InputError("a periodic axis of " + format_g(per.len[std::size_t(a)]) +
                         " (solver units) is shorter than three cells of 2 Rmax + skin = " + format_g(h));
      g.nc[a] = int(std::min(cells, 1e6));
      g.hc[a] = per.len[std::size_t(a)] / g.nc[a];
    }
  auto grid_dims = [&]() {
    for (int a = 0; a < 3; ++a) {
      if (per.on[std::size_t(a)]) continue;
      // In double first: a far-flung grain makes the quotient too large for an int.
      g.nc[a] = (a == 2 && dimension == 2) ? 1 : int(std::clamp(std::floor((hi[a] - lo[a]) / h), 0.0, 1e8)) + 1;
      g.hc[a] = h;
    }
  };
  grid_dims();
  // Guard against a few far-flung grains blowing up the grid.
  while (double(g.nc[0]) * g.nc[1] * g.nc[2] > 8.0 * n + 1000.0 &&
         !(per.on[0] && per.on[1] && (per.on[2] || dimension == 2))) {
    h *= 1.5;
    grid_dims();
  }
  g.lo = lo;
  g.ncells = g.nc[0] * g.nc[1] * g.nc[2];
  return g;
}

/// 4. The listed bonds (intact, or broken force-free) by the lower particle index of their pair.
struct BondRows {
  std::vector<int> start, items, index_of_tag;
};

BondRows bonds_by_row(const Particles& p, const BondList& bonds) {
  const int n = int(p.size());
  BondRows r;
  r.index_of_tag.assign(std::size_t(n), -1);
  for (int i = 0; i < n; ++i) r.index_of_tag[std::size_t(p.tag[std::size_t(i)])] = i;
  r.start.assign(std::size_t(n) + 1, 0);
  auto low_index = [&](std::size_t b) {
    return std::min(r.index_of_tag[std::size_t(bonds.tag_a[b])], r.index_of_tag[std::size_t(bonds.tag_b[b])]);
  };
  for (std::size_t b = 0; b < bonds.size(); ++b)
    if (bonds.listed(b)) ++r.start[std::size_t(low_index(b)) + 1];
  for (int i = 0; i < n; ++i) r.start[std::size_t(i) + 1] += r.start[std::size_t(i)];
  r.items.resize(std::size_t(r.start[std::size_t(n)]));
  std::vector<int> fill(r.start.begin(), r.start.end() - 1);
  for (std::size_t b = 0; b < bonds.size(); ++b)
    if (bonds.listed(b)) r.items[std::size_t(fill[std::size_t(low_index(b))]++)] = int(b);
  return r;
}

/// The image code of the partner at xj seen from xi by the minimum image (bonded pairs).
int min_image_code(const Vec3& xi, const Vec3& xj, const Periodicity& per) {
  int code = 0, mul = 1;
  for (int a = 0; a < 3; ++a, mul *= 3) {
    int s = 0;
    if (per.on[std::size_t(a)]) {
      const double d = xj[a] - xi[a], len = per.len[std::size_t(a)];
      s = d > 0.5 * len ? -1 : d < -0.5 * len ? 1 : 0;
    }
    code += (s + 1) * mul;
  }
  return code;
}

/// A neighbour cell index past either end of a periodic axis wraps, and its grains are seen
/// through the image one period away (image shift s per axis; the code adds s + 1).
int wrap_cell(const Periodicity& per, const CellGrid& g, int a, int c, int& s) {
  s = 0;
  if (!per.on[std::size_t(a)]) return c;
  if (c < 0) { s = -1; return c + g.nc[a]; }
  if (c >= g.nc[a]) { s = 1; return c - g.nc[a]; }
  return c;
}

/// One thread's rows of the new list, in its own buffers.
struct Block {
  std::vector<int> partners, bond_of, row_end;
  std::vector<Vec3> shear;
  std::vector<unsigned char> touching, image;
};

/// What the row search reads.
struct RowSearch {
  const Particles& p;
  const CellGrid& grid;
  const std::vector<int>& cell_of;
  const std::vector<int>& cell_start;
  const std::vector<int>& cell_items;
  const BondList* bonds;  // null: no bonds listed
  const BondRows& bond_rows;
  const CarriedHistories& hist;
  const Periodicity& per;
  double skin;
  int dimension;
};

/// 5. Rows [row_lo, row_hi): the row's bonds first (whatever the distance), then the pairs j > i
/// within ri + rj + skin from the 9 (2D) or 27 neighbour cells, with their carried histories.
void list_rows(const RowSearch& q, int row_lo, int row_hi, Block& out) {
  const Particles& p = q.p;
  const CellGrid& g = q.grid;
  const bool with_bonds = q.bonds != nullptr;
  const bool periodic = q.per.any();
  const int zr = q.dimension == 2 ? 0 : 1;
  out.row_end.resize(std::size_t(row_hi - row_lo));
  out.partners.reserve(std::size_t(row_hi - row_lo) * 8);
  out.shear.reserve(std::size_t(row_hi - row_lo) * 8);
  for (int i = row_lo; i < row_hi; ++i) {
    const Vec3 xi = p.x[std::size_t(i)];
    const double ri = p.r[std::size_t(i)];
    const int ci = q.cell_of[std::size_t(i)];
    const int cx = ci % g.nc[0], cy = (ci / g.nc[0]) % g.nc[1], cz = ci / (g.nc[0] * g.nc[1]);
    const int ti = p.tag[std::size_t(i)];
    const std::size_t row_start = out.partners.size();
    if (with_bonds)
      for (int e = q.bond_rows.start[std::size_t(i)]; e < q.bond_rows.start[std::size_t(i) + 1]; ++e) {
        const std::size_t b = std::size_t(q.bond_rows.items[std::size_t(e)]);
        const int ta = q.bonds->tag_a[b], tb = q.bonds->tag_b[b];
        const int jb = q.bond_rows.index_of_tag[std::size_t(ta == ti ? tb : ta)];  // the partner, j > i
        out.partners.push_back(jb);
        if (periodic) out.image.push_back(static_cast<unsigned char>(min_image_code(xi, p.x[std::size_t(jb)], q.per)));
        out.touching.push_back(q.bonds->intact(b) ? pair_kind::Bonded : pair_kind::CementContact);
        out.shear.push_back(Vec3::Zero());
        out.bond_of.push_back(int(b));
      }
    const std::size_t bonded_end = out.partners.size();
    for (int dz = -zr; dz <= zr; ++dz) {
      int sz;
      const int z = wrap_cell(q.per, g, 2, cz + dz, sz);
      if (z < 0 || z >= g.nc[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        int sy;
        const int y = wrap_cell(q.per, g, 1, cy + dy, sy);
        if (y < 0 || y >= g.nc[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          int sx;
          const int x = wrap_cell(q.per, g, 0, cx + dx, sx);
          if (x < 0 || x >= g.nc[0]) continue;
          const int code = (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1);
          const Vec3 shift = periodic ? q.per.shift(code) : Vec3::Zero();
          const int c = (z * g.nc[1] + y) * g.nc[0] + x;
          for (int k = q.cell_start[std::size_t(c)]; k < q.cell_start[std::size_t(c) + 1]; ++k) {
            const int j = q.cell_items[std::size_t(k)];
            if (j <= i) continue;
            const double cut = ri + p.r[std::size_t(j)] + q.skin;
            if ((p.x[std::size_t(j)] + shift - xi).squaredNorm() >= cut * cut) continue;
            if (bonded_end > row_start &&  // listed above as a bond (a row has a few at most)
                std::find(out.partners.begin() + std::ptrdiff_t(row_start),
                          out.partners.begin() + std::ptrdiff_t(bonded_end), j) !=
                    out.partners.begin() + std::ptrdiff_t(bonded_end))
              continue;
            out.partners.push_back(j);
            if (periodic) out.image.push_back(static_cast<unsigned char>(code));
            const Vec3 s = q.hist.find(ti, p.tag[std::size_t(j)]);
            out.touching.push_back(s.squaredNorm() > 0 ? pair_kind::Contact : pair_kind::Apart);
            out.shear.push_back(s);
            if (with_bonds) out.bond_of.push_back(-1);
          }
        }
      }
    }
    out.row_end[std::size_t(i - row_lo)] = int(out.partners.size());
  }
}

/// The particles into the grid's cells: each particle's cell and the cells' members (CSR).
void bin_particles(const Particles& p, const CellGrid& g, std::vector<int>& cell_of, std::vector<int>& cell_start,
                   std::vector<int>& cell_items) {
  const int n = int(p.size());
  cell_of.resize(std::size_t(n));
  cell_start.assign(std::size_t(g.ncells) + 1, 0);
  for (int i = 0; i < n; ++i) {
    cell_of[std::size_t(i)] = g.index(p.x[std::size_t(i)]);
    ++cell_start[std::size_t(cell_of[std::size_t(i)]) + 1];
  }
  for (int c = 0; c < g.ncells; ++c) cell_start[std::size_t(c) + 1] += cell_start[std::size_t(c)];
  cell_items.resize(std::size_t(n));
  std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
  for (int i = 0; i < n; ++i) cell_items[std::size_t(fill[std::size_t(cell_of[std::size_t(i)])]++)] = i;
}

/// 3. The particles in cell order (new index k = old index perm[k]).
void sort_particles(Particles& p, const std::vector<int>& perm) {
  apply_perm(p.id, perm); apply_perm(p.tag, perm); apply_perm(p.x, perm); apply_perm(p.v, perm);
  apply_perm(p.w, perm); apply_perm(p.f, perm); apply_perm(p.t, perm); apply_perm(p.r, perm);
  apply_perm(p.m, perm); apply_perm(p.inv_m, perm); apply_perm(p.inv_I, perm);
}

}  // namespace

void NeighborList::build(Particles& p, int dimension, bool reorder,
                         const std::function<void(const std::vector<int>&)>& on_permute,
                         const BondList* bonds, int threads, const Periodicity& per) {
  const int n = int(p.size());
  wrap_into_period(p, per);
  const CarriedHistories hist = gather_histories(*this, p);
  const CellGrid grid = make_cell_grid(p, dimension, skin, per);
  bin_particles(p, grid, cell_of_, cell_start_, cell_items_);
  if (reorder) {
    const std::vector<int> perm = cell_items_;
    sort_particles(p, perm);
    if (on_permute) on_permute(perm);
    bin_particles(p, grid, cell_of_, cell_start_, cell_items_);
  }
  const bool with_bonds = bonds && bonds->size() > 0;
  const BondRows bond_rows = with_bonds ? bonds_by_row(p, *bonds) : BondRows{};
  const RowSearch search{p,    grid,       cell_of_, cell_start_, cell_items_, with_bonds ? bonds : nullptr,
                         bond_rows, hist, per,      skin,        dimension};

  // The rows are split into contiguous blocks, one per thread; each block is listed into its own
  // buffers, then the blocks are joined in row order, so the list is the same whatever the
  // thread count.
  const bool periodic = per.any();
  const int nt = std::max(1, std::min(threads, n / 256));
  std::vector<Block> blocks(static_cast<std::size_t>(nt));
  std::vector<std::size_t> block_offset(std::size_t(nt) + 1, 0);
  offsets.assign(std::size_t(n) + 1, 0);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int row_lo = int(std::int64_t(n) * t / nt), row_hi = int(std::int64_t(n) * (t + 1) / nt);
    Block& blk = blocks[std::size_t(t)];
    list_rows(search, row_lo, row_hi, blk);
#pragma omp barrier
#pragma omp single
    {
      for (int b = 0; b < nt; ++b) block_offset[std::size_t(b) + 1] = block_offset[std::size_t(b)] + blocks[std::size_t(b)].partners.size();
      const std::size_t total = block_offset[std::size_t(nt)];
      partners.resize(total);
      shear.resize(total);
      touching.resize(total);
      bond_of.assign(with_bonds ? total : 0, -1);
      image.assign(periodic ? total : 0, 13);
    }
    const std::size_t o = block_offset[std::size_t(t)];
    std::copy(blk.partners.begin(), blk.partners.end(), partners.begin() + std::ptrdiff_t(o));
    std::copy(blk.shear.begin(), blk.shear.end(), shear.begin() + std::ptrdiff_t(o));
    std::copy(blk.touching.begin(), blk.touching.end(), touching.begin() + std::ptrdiff_t(o));
    if (with_bonds) std::copy(blk.bond_of.begin(), blk.bond_of.end(), bond_of.begin() + std::ptrdiff_t(o));
    if (periodic) std::copy(blk.image.begin(), blk.image.end(), image.begin() + std::ptrdiff_t(o));
    for (int i = row_lo; i < row_hi; ++i) offsets[std::size_t(i) + 1] = int(o) + blk.row_end[std::size_t(i - row_lo)];
  }
  ref_x = p.x;
  ++builds;
}

}  // namespace sedrock::dem
