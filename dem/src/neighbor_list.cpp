// Cell-grid construction of the Verlet list and the carrying of tangential histories by tag.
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

}  // namespace

void NeighborList::build(Particles& p, int dimension, bool reorder,
                         const std::function<void(const std::vector<int>&)>& on_permute,
                         const BondList* bonds, int threads, const Periodicity& per) {
  const int n = int(p.size());
  // 0. Periodic axes: every centre back into [lo, lo + len).
  if (per.any())
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a)
        if (per.on[std::size_t(a)]) {
          double& x = p.x[std::size_t(i)][a];
          const double lo_a = per.lo[std::size_t(a)], len = per.len[std::size_t(a)];
          x = lo_a + std::fmod(x - lo_a, len);
          if (x < lo_a) x += len;
          if (x >= lo_a + len) x = lo_a;  // fmod of a value a hair below len, plus len, rounds up
        }
  // 1. Gather the live histories by the lower tag of each pair.
  std::vector<int> hist_start(std::size_t(n) + 1, 0);
  std::vector<HistoryEntry> hist;
  if (offsets.size() == std::size_t(n) + 1 && touching.size() == shear.size()) {
    for (int i = 0; i < n; ++i)
      for (int k = offsets[i]; k < offsets[i + 1]; ++k)
        if (touching[std::size_t(k)] == pair_kind::Contact && shear[std::size_t(k)].squaredNorm() > 0) {
          const int ta = p.tag[std::size_t(i)], tb = p.tag[std::size_t(partners[std::size_t(k)])];
          ++hist_start[std::size_t(std::min(ta, tb)) + 1];
        }
    for (int i = 0; i < n; ++i) hist_start[std::size_t(i) + 1] += hist_start[std::size_t(i)];
    hist.resize(std::size_t(hist_start[std::size_t(n)]));
    std::vector<int> fill(hist_start.begin(), hist_start.end() - 1);
    for (int i = 0; i < n; ++i)
      for (int k = offsets[i]; k < offsets[i + 1]; ++k) {
        const Vec3& s = shear[std::size_t(k)];
        if (touching[std::size_t(k)] == pair_kind::Contact && s.squaredNorm() > 0) {
          const int ta = p.tag[std::size_t(i)], tb = p.tag[std::size_t(partners[std::size_t(k)])];
          const int lo = std::min(ta, tb), hi = std::max(ta, tb);
          hist[std::size_t(fill[std::size_t(lo)]++)] = HistoryEntry{hi, ta < tb ? s : Vec3(-s)};
        }
      }
  }

  // 2. Cell grid over the particles' bounding box; cell size = largest contact range.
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
  int nc[3];
  double hc[3];  // cell size per axis: h, or the period divided into whole cells
  for (int a = 0; a < 3; ++a)
    if (per.on[std::size_t(a)]) {
      lo[a] = per.lo[std::size_t(a)];
      const double cells = std::floor(per.len[std::size_t(a)] / h);
      if (!(cells >= 3))
        throw InputError("a periodic axis of " + format_g(per.len[std::size_t(a)]) +
                         " (solver units) is shorter than three cells of 2 Rmax + skin = " + format_g(h));
      nc[a] = int(std::min(cells, 1e6));
      hc[a] = per.len[std::size_t(a)] / nc[a];
    }
  auto grid_dims = [&]() {
    for (int a = 0; a < 3; ++a) {
      if (per.on[std::size_t(a)]) continue;
      // In double first: a far-flung grain makes the quotient too large for an int.
      nc[a] = (a == 2 && dimension == 2) ? 1 : int(std::clamp(std::floor((hi[a] - lo[a]) / h), 0.0, 1e8)) + 1;
      hc[a] = h;
    }
  };
  grid_dims();
  // Guard against a few far-flung grains blowing up the grid.
  while (double(nc[0]) * nc[1] * nc[2] > 8.0 * n + 1000.0 &&
         !(per.on[0] && per.on[1] && (per.on[2] || dimension == 2))) {
    h *= 1.5;
    grid_dims();
  }
  const int ncells = nc[0] * nc[1] * nc[2];
  auto cell_index = [&](const Vec3& x) {
    int c[3];
    for (int a = 0; a < 3; ++a) {
      const double q = (x[a] - lo[a]) / hc[a];
      c[a] = q >= 0 ? int(std::min(q, double(nc[a] - 1))) : 0;
    }
    return (c[2] * nc[1] + c[1]) * nc[0] + c[0];
  };
  auto bin = [&]() {
    cell_of_.resize(std::size_t(n));
    cell_start_.assign(std::size_t(ncells) + 1, 0);
    for (int i = 0; i < n; ++i) {
      cell_of_[std::size_t(i)] = cell_index(p.x[std::size_t(i)]);
      ++cell_start_[std::size_t(cell_of_[std::size_t(i)]) + 1];
    }
    for (int c = 0; c < ncells; ++c) cell_start_[std::size_t(c) + 1] += cell_start_[std::size_t(c)];
    cell_items_.resize(std::size_t(n));
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) cell_items_[std::size_t(fill[std::size_t(cell_of_[std::size_t(i)])]++)] = i;
  };
  bin();

  // 3. Optional spatial sort: particles in cell order.
  if (reorder) {
    const std::vector<int> perm = cell_items_;
    apply_perm(p.id, perm); apply_perm(p.tag, perm); apply_perm(p.x, perm); apply_perm(p.v, perm);
    apply_perm(p.w, perm); apply_perm(p.f, perm); apply_perm(p.t, perm); apply_perm(p.r, perm);
    apply_perm(p.m, perm); apply_perm(p.inv_m, perm); apply_perm(p.inv_I, perm);
    if (on_permute) on_permute(perm);
    bin();
  }

  // 4. Intact (and broken force-free) bonds by the lower particle index of their pair (after any reordering).
  const bool with_bonds = bonds && bonds->size() > 0;
  std::vector<int> bond_start, bond_items, index_of_tag;
  if (with_bonds) {
    index_of_tag.assign(std::size_t(n), -1);
    for (int i = 0; i < n; ++i) index_of_tag[std::size_t(p.tag[std::size_t(i)])] = i;
    bond_start.assign(std::size_t(n) + 1, 0);
    auto low_index = [&](std::size_t b) {
      return std::min(index_of_tag[std::size_t(bonds->tag_a[b])], index_of_tag[std::size_t(bonds->tag_b[b])]);
    };
    for (std::size_t b = 0; b < bonds->size(); ++b)
      if (bonds->listed(b)) ++bond_start[std::size_t(low_index(b)) + 1];
    for (int i = 0; i < n; ++i) bond_start[std::size_t(i) + 1] += bond_start[std::size_t(i)];
    bond_items.resize(std::size_t(bond_start[std::size_t(n)]));
    std::vector<int> fill(bond_start.begin(), bond_start.end() - 1);
    for (std::size_t b = 0; b < bonds->size(); ++b)
      if (bonds->listed(b)) bond_items[std::size_t(fill[std::size_t(low_index(b))]++)] = int(b);
  }

  // 5. Pairs j > i within ri + rj + skin, and their carried-over histories. The rows are split
  // into contiguous blocks, one per thread; each block is listed into its own buffers, then the
  // blocks are joined in row order, so the list is the same whatever the thread count.
  const int zr = dimension == 2 ? 0 : 1;
  const int nt = std::max(1, std::min(threads, n / 256));
  struct Block {
    std::vector<int> partners, bond_of, row_end;
    std::vector<Vec3> shear;
    std::vector<unsigned char> touching, image;
  };
  const bool periodic = per.any();
  // The image code of the partner j seen from i by the minimum image (bonded pairs).
  auto min_image = [&](const Vec3& xi, const Vec3& xj) {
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
  };
  std::vector<Block> blocks(static_cast<std::size_t>(nt));
  auto list_rows = [&](int row_lo, int row_hi, Block& out) {
    out.row_end.resize(std::size_t(row_hi - row_lo));
    out.partners.reserve(std::size_t(row_hi - row_lo) * 8);
    out.shear.reserve(std::size_t(row_hi - row_lo) * 8);
    for (int i = row_lo; i < row_hi; ++i) {
      const Vec3 xi = p.x[std::size_t(i)];
      const double ri = p.r[std::size_t(i)];
      const int ci = cell_of_[std::size_t(i)];
      const int cx = ci % nc[0], cy = (ci / nc[0]) % nc[1], cz = ci / (nc[0] * nc[1]);
      const int ti = p.tag[std::size_t(i)];
      const std::size_t row_start = out.partners.size();
      if (with_bonds)
        for (int e = bond_start[std::size_t(i)]; e < bond_start[std::size_t(i) + 1]; ++e) {
          const std::size_t b = std::size_t(bond_items[std::size_t(e)]);
          const int ta = bonds->tag_a[b], tb = bonds->tag_b[b];
          const int jb = index_of_tag[std::size_t(ta == ti ? tb : ta)];  // the partner, j > i
          out.partners.push_back(jb);
          if (periodic) out.image.push_back(static_cast<unsigned char>(min_image(xi, p.x[std::size_t(jb)])));
          out.touching.push_back(bonds->intact(b) ? pair_kind::Bonded : pair_kind::CementContact);
          out.shear.push_back(Vec3::Zero());
          out.bond_of.push_back(int(b));
        }
      const std::size_t bonded_end = out.partners.size();
      // A neighbour cell index past either end of a periodic axis wraps, and its grains are seen
      // through the image one period away (image code s + 1 per axis, 13 = none).
      auto wrap = [&](int a, int c, int& s) {
        s = 0;
        if (!per.on[std::size_t(a)]) return c;
        if (c < 0) { s = -1; return c + nc[a]; }
        if (c >= nc[a]) { s = 1; return c - nc[a]; }
        return c;
      };
      for (int dz = -zr; dz <= zr; ++dz) {
        int sz;
        const int z = wrap(2, cz + dz, sz);
        if (z < 0 || z >= nc[2]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          int sy;
          const int y = wrap(1, cy + dy, sy);
          if (y < 0 || y >= nc[1]) continue;
          for (int dx = -1; dx <= 1; ++dx) {
            int sx;
            const int x = wrap(0, cx + dx, sx);
            if (x < 0 || x >= nc[0]) continue;
            const int code = (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1);
            const Vec3 shift = periodic ? per.shift(code) : Vec3::Zero();
            const int c = (z * nc[1] + y) * nc[0] + x;
            for (int k = cell_start_[std::size_t(c)]; k < cell_start_[std::size_t(c) + 1]; ++k) {
              const int j = cell_items_[std::size_t(k)];
              if (j <= i) continue;
              const double cut = ri + p.r[std::size_t(j)] + skin;
              if ((p.x[std::size_t(j)] + shift - xi).squaredNorm() >= cut * cut) continue;
              if (bonded_end > row_start &&  // listed above as a bond (a row has a few at most)
                  std::find(out.partners.begin() + std::ptrdiff_t(row_start),
                            out.partners.begin() + std::ptrdiff_t(bonded_end), j) !=
                      out.partners.begin() + std::ptrdiff_t(bonded_end))
                continue;
              out.partners.push_back(j);
              if (periodic) out.image.push_back(static_cast<unsigned char>(code));
              Vec3 s = Vec3::Zero();
              if (!hist.empty()) {
                const int tj = p.tag[std::size_t(j)];
                const int a = std::min(ti, tj), b = std::max(ti, tj);
                for (int e = hist_start[std::size_t(a)]; e < hist_start[std::size_t(a) + 1]; ++e)
                  if (hist[std::size_t(e)].partner_tag == b) {
                    s = ti < tj ? hist[std::size_t(e)].shear : Vec3(-hist[std::size_t(e)].shear);
                    break;
                  }
              }
              out.touching.push_back(s.squaredNorm() > 0 ? pair_kind::Contact : pair_kind::Apart);
              out.shear.push_back(s);
              if (with_bonds) out.bond_of.push_back(-1);
            }
          }
        }
      }
      out.row_end[std::size_t(i - row_lo)] = int(out.partners.size());
    }
  };
  std::vector<std::size_t> block_offset(std::size_t(nt) + 1, 0);
  offsets.assign(std::size_t(n) + 1, 0);
#pragma omp parallel num_threads(nt)
  {
    const int t = omp_get_thread_num();
    const int row_lo = int(std::int64_t(n) * t / nt), row_hi = int(std::int64_t(n) * (t + 1) / nt);
    Block& blk = blocks[std::size_t(t)];
    list_rows(row_lo, row_hi, blk);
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
