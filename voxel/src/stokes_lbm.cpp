// TRT lattice Boltzmann (D3Q19, linear Stokes equilibrium) on the pore graph (stokes_lbm.hpp).
//
// Storage: populations as deviations from the rest state, f̃_q = f_q − w_q (ρ0 = 1), in two
// structure-of-arrays buffers (q·N + n); one int32 link per node and moving direction giving where
// the population arriving at the node comes from (pull streaming): the neighbour's outgoing
// population, or the node's own opposite one when the neighbour is solid (half-way bounce-back:
// the wall sits on the voxel face). A step reads one buffer and writes the other; every node is
// independent, so the trajectory is the same for every thread count, and the sums of a check are
// taken over fixed blocks of nodes and added in block order (bitwise reproducible).
//
// Collision of the pair (q, q̄), q̄ = −q, with u = Σ f̃ c + F/2 and δρ = Σ f̃:
//   f± = (f_q ± f_q̄)/2, e+ = w_q δρ, e− = 3 w_q c_q·u,
//   f_q  ← f_q − ω+ (f+ − e+) − ω− (f− − e−) + (1 − ω−/2) 3 w_q c_q·F
//   f_q̄  ← f_q̄ − ω+ (f+ − e+) + ω− (f− − e−) − (1 − ω−/2) 3 w_q c_q·F
// which recovers ∂t u = −∇p + ν∇²u + F, ∇·u = 0 in the steady state (no inertia: Stokes).
#include "sedrock/voxel/stokes_lbm.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#if defined(__linux__)
#include <sys/mman.h>
#endif
#include <sstream>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sedrock/voxel/errors.hpp"

namespace sedrock::voxel {

namespace {

constexpr int kQ = 19;
constexpr int kC[kQ][3] = {{0, 0, 0},  {1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 0, 1},  {0, 0, -1},
                           {1, 1, 0},  {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 0, 1},  {-1, 0, -1}, {1, 0, -1},
                           {-1, 0, 1}, {0, 1, 1},  {0, -1, -1}, {0, 1, -1}, {0, -1, 1}};
constexpr double kW[kQ] = {1.0 / 3,  1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18, 1.0 / 18,
                           1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36,
                           1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
constexpr int opposite(int q) { return q == 0 ? 0 : (q % 2 == 1 ? q + 1 : q - 1); }
constexpr std::int64_t kBlock = 4096;  // nodes per block of the checks' sums (a multiple of kLanes)
constexpr double kStreamStoreBytes = 64.0 * 1024 * 1024;

enum NodeTag : std::uint8_t { kInSample = 1, kInletLayer = 2, kOutletLayer = 4 };

/// The per-check sums of one block of nodes.
struct BlockSums {
  double flux = 0;       // Σ u_axis over the sample's nodes
  double rho_in = 0;     // Σ δρ over the inlet reservoir's layer next to the sample
  double rho_out = 0;    // Σ δρ over the outlet reservoir's layer next to the sample
  double max_speed2 = 0; // max |u|² over the sample's nodes
};

/// An array of doubles on 64-byte (cache-line) boundaries, for whole-line streaming stores.
class AlignedDoubles {
 public:
  AlignedDoubles() = default;
  explicit AlignedDoubles(std::size_t n)
      : data_(static_cast<double*>(::operator new[](bytes(n), std::align_val_t(kAlign)))), bytes_(bytes(n)) {
#if defined(__linux__)
    // Huge pages where the kernel grants them on request: a step runs 38 streams through the
    // buffers, and 4 KiB pages cost a TLB miss every few nodes.
    madvise(data_, bytes_, MADV_HUGEPAGE);
#endif
    std::fill(data_, data_ + n, 0.0);
  }
  AlignedDoubles(AlignedDoubles&& o) noexcept : data_(o.data_), bytes_(o.bytes_) { o.data_ = nullptr; o.bytes_ = 0; }
  AlignedDoubles& operator=(AlignedDoubles&& o) noexcept {
    std::swap(data_, o.data_);
    std::swap(bytes_, o.bytes_);
    return *this;
  }
  AlignedDoubles(const AlignedDoubles&) = delete;
  AlignedDoubles& operator=(const AlignedDoubles&) = delete;
  ~AlignedDoubles() { ::operator delete[](data_, std::align_val_t(kAlign)); }
  double* data() { return data_; }

 private:
  static constexpr std::size_t kAlign = 2 * 1024 * 1024;
  static std::size_t bytes(std::size_t n) { return (n * sizeof(double) + kAlign - 1) / kAlign * kAlign; }
  double* data_ = nullptr;
  std::size_t bytes_ = 0;
};

/// Nodes are updated in chunks of kLanes consecutive nodes: their populations are gathered into a
/// small staging array, collided there (a loop over the chunk's nodes that the compiler
/// vectorises), and written out as one whole cache line per population.
constexpr std::int64_t kLanes = 8;
constexpr std::int64_t kPrefetchNodes = 4 * kLanes;

struct Lattice {
  std::int64_t n = 0;        // fluid nodes
  std::int64_t stride = 0;   // n rounded up to kLanes: the length of one population's array
  AlignedDoubles f, g;       // populations, q·stride + node
  /// 18 per node (q = 1..18), the source index into the buffer, chunk-major:
  /// links[(chunk·18 + q − 1)·kLanes + lane]. The padding nodes past n read slot 0 and are never read.
  std::vector<std::int32_t> links;
  std::vector<std::uint8_t> tags;  // per node (stride of them; 0 on padding nodes)
  /// The sample's pore voxels over its pore–solid voxel faces (its bounced face links): the
  /// hydraulic radius in voxels, infinite without solid.
  double hydraulic_radius = 0;
};

/// The node at voxel c − shift (wrapping where the graph wraps), or −1 for solid, a dropped voxel or
/// outside the domain.
std::int32_t node_at(const PoreGraph& pg, const std::array<std::int64_t, 3>& c, const int (&shift)[3]) {
  std::array<std::int64_t, 3> s{c[0] - shift[0], c[1] - shift[1], c[2] - shift[2]};
  for (int a = 0; a < 3; ++a) {
    if (s[a] >= 0 && s[a] < pg.dims[a]) continue;
    if (!pg.wraps[a]) return -1;
    s[a] = (s[a] + pg.dims[a]) % pg.dims[a];
  }
  return pg.node_of_voxel[pg.voxel_index(s[0], s[1], s[2])];
}

Lattice build_lattice(const PoreGraph& pg, int nt, bool seal_edges) {
  Lattice lat;
  lat.n = pg.node_count();
  lat.stride = (lat.n + kLanes - 1) / kLanes * kLanes;
  if (lat.stride * kQ >= std::numeric_limits<std::int32_t>::max())
    throw InputError("image: " + std::to_string(lat.n) + " fluid nodes exceed the 32-bit links of the flow solver (" +
                     std::to_string(std::numeric_limits<std::int32_t>::max() / kQ - kLanes) + " at most)");
  const std::int64_t n = lat.n, stride = lat.stride;
  lat.links.assign(static_cast<std::size_t>(stride * 18), 0);
  lat.tags.assign(static_cast<std::size_t>(stride), 0);
  std::int64_t sample_faces = 0;
#pragma omp parallel for schedule(static) num_threads(nt) reduction(+ : sample_faces)
  for (std::int64_t node = 0; node < n; ++node) {
    const auto& c = pg.coords[node];
    const std::int64_t chunk = node / kLanes, lane = node % kLanes;
    const std::array<std::int64_t, 3> c3{c[0], c[1], c[2]};
    int faces = 0;  // the face links (q = 1..6) that bounce back
    for (int q = 1; q < kQ; ++q) {
      std::int32_t m = node_at(pg, c3, kC[q]);
      if (m >= 0 && seal_edges && q >= 7) {
        // A diagonal link between two pore voxels that share only an edge, the two voxels beside
        // the edge being solid: the link passes through the solid's edge, where the pore space has
        // no opening. Bounce back, as a face-based finite-volume mesh of the voxels does.
        int first[3] = {0, 0, 0}, second[3] = {0, 0, 0};
        bool have_first = false;
        for (int a = 0; a < 3; ++a) {
          if (kC[q][a] == 0) continue;
          (have_first ? second : first)[a] = kC[q][a];
          have_first = true;
        }
        if (node_at(pg, c3, first) < 0 && node_at(pg, c3, second) < 0) m = -1;
      }
      if (m < 0 && q <= 6) ++faces;
      lat.links[(chunk * 18 + (q - 1)) * kLanes + lane] =
          m >= 0 ? static_cast<std::int32_t>(q * stride + m) : static_cast<std::int32_t>(opposite(q) * stride + node);
    }
    const std::int64_t sc = pg.sample_coordinate(node);
    std::uint8_t t = 0;
    if (sc >= 0 && sc < pg.sample_length) {
      t |= kInSample;
      sample_faces += faces;
    }
    if (pg.pad > 0 && sc == -1) t |= kInletLayer;
    if (pg.pad > 0 && sc == pg.sample_length) t |= kOutletLayer;
    lat.tags[node] = t;
  }
  lat.hydraulic_radius = sample_faces > 0 ? double(pg.sample_nodes) / double(sample_faces)
                                          : std::numeric_limits<double>::infinity();
  lat.f = AlignedDoubles(static_cast<std::size_t>(stride * kQ));
  lat.g = AlignedDoubles(static_cast<std::size_t>(stride * kQ));
  return lat;
}

/// Parameters of one step.
struct StepParams {
  double omega_plus, omega_minus;
  double force[3];        // lattice force density
  int axis;
  bool stream_stores;     // write with non-temporal stores (lattices larger than the caches)
};

/// Store one chunk's population q: a whole cache line.
inline void store_line(double* __restrict dst, const double* __restrict v, bool stream) {
#if defined(__SSE2__)
  if (stream) {
    for (int i = 0; i < kLanes; i += 2) _mm_stream_pd(dst + i, _mm_load_pd(v + i));
    return;
  }
#endif
  (void)stream;
  for (int i = 0; i < kLanes; ++i) dst[i] = v[i];
}

/// One collide-and-stream step from `src` to `dst` over nodes [begin, end) (begin a multiple of
/// kLanes; end a multiple of kLanes or the stride). With kMeasure the block's sums are returned
/// (moments of the populations arriving in this step). The moments and the nine pairs are written
/// out for D3Q19 (kC's order), so that no velocity table is read in the loop.
template <bool kMeasure>
inline __attribute__((always_inline)) BlockSums step_range(const Lattice& lat, const double* __restrict src, double* __restrict dst, const StepParams& p,
                     std::int64_t begin, std::int64_t end) {
  BlockSums s;
  const std::int64_t stride = lat.stride;
  const std::int32_t* __restrict links = lat.links.data();
  const double op = p.omega_plus, om = p.omega_minus;
  const double fx = p.force[0], fy = p.force[1], fz = p.force[2];
  constexpr double w1 = 1.0 / 18, w2 = 1.0 / 36, t1 = 3.0 * w1, t2 = 3.0 * w2, w0 = 1.0 / 3;
  // (1 − ω−/2)·3 w_q c_q·F for the first member of each pair.
  const double g = 1.0 - 0.5 * om;
  const double s1 = g * t1 * fx, s3 = g * t1 * fy, s5 = g * t1 * fz, s7 = g * t2 * (fx + fy), s9 = g * t2 * (fx - fy),
               s11 = g * t2 * (fx + fz), s13 = g * t2 * (fx - fz), s15 = g * t2 * (fy + fz), s17 = g * t2 * (fy - fz);
  alignas(64) double in[kQ][kLanes];
  alignas(64) double out[kQ][kLanes];
  alignas(64) double uxs[kLanes], uys[kLanes], uzs[kLanes], rhos[kLanes];
  for (std::int64_t chunk = begin; chunk < end; chunk += kLanes) {
    const std::int32_t* __restrict l = links + chunk * 18;
    if (chunk + kPrefetchNodes < end) {
      const std::int32_t* lp = l + kPrefetchNodes * 18;
      for (int q = 0; q < 18; ++q) {
        __builtin_prefetch(src + lp[q * kLanes], 0, 2);
        __builtin_prefetch(src + lp[q * kLanes + kLanes - 1], 0, 2);
      }
    }
    for (int i = 0; i < kLanes; ++i) in[0][i] = src[chunk + i];
    for (int q = 1; q < kQ; ++q)
      for (int i = 0; i < kLanes; ++i) in[q][i] = src[l[(q - 1) * kLanes + i]];
    for (int i = 0; i < kLanes; ++i) {
      const double f0 = in[0][i], f1 = in[1][i], f2 = in[2][i], f3 = in[3][i], f4 = in[4][i], f5 = in[5][i],
                   f6 = in[6][i], f7 = in[7][i], f8 = in[8][i], f9 = in[9][i], f10 = in[10][i], f11 = in[11][i],
                   f12 = in[12][i], f13 = in[13][i], f14 = in[14][i], f15 = in[15][i], f16 = in[16][i],
                   f17 = in[17][i], f18 = in[18][i];
      const double rho =
          f0 + f1 + f2 + f3 + f4 + f5 + f6 + f7 + f8 + f9 + f10 + f11 + f12 + f13 + f14 + f15 + f16 + f17 + f18;
      const double ux = (f1 - f2) + (f7 - f8) + (f9 - f10) + (f11 - f12) + (f13 - f14) + 0.5 * fx;
      const double uy = (f3 - f4) + (f7 - f8) - (f9 - f10) + (f15 - f16) + (f17 - f18) + 0.5 * fy;
      const double uz = (f5 - f6) + (f11 - f12) - (f13 - f14) + (f15 - f16) - (f17 - f18) + 0.5 * fz;
      if constexpr (kMeasure) {
        uxs[i] = ux;
        uys[i] = uy;
        uzs[i] = uz;
        rhos[i] = rho;
      }
      out[0][i] = f0 - op * (f0 - w0 * rho);
      const double e1 = w1 * rho, e2 = w2 * rho;
      // The pair (q, q + 1): symmetric part relaxes to w ρ at ω+, antisymmetric to 3 w c·u at ω−.
#define SEDROCK_TRT_PAIR(Q, R, E, T, CU, SRC)                 \
  {                                                           \
    const double a = op * (0.5 * (f##Q + f##R) - (E));        \
    const double b = om * (0.5 * (f##Q - f##R) - (T) * (CU)); \
    out[Q][i] = f##Q - a - b + (SRC);                         \
    out[R][i] = f##R - a + b - (SRC);                         \
  }
      SEDROCK_TRT_PAIR(1, 2, e1, t1, ux, s1)
      SEDROCK_TRT_PAIR(3, 4, e1, t1, uy, s3)
      SEDROCK_TRT_PAIR(5, 6, e1, t1, uz, s5)
      SEDROCK_TRT_PAIR(7, 8, e2, t2, ux + uy, s7)
      SEDROCK_TRT_PAIR(9, 10, e2, t2, ux - uy, s9)
      SEDROCK_TRT_PAIR(11, 12, e2, t2, ux + uz, s11)
      SEDROCK_TRT_PAIR(13, 14, e2, t2, ux - uz, s13)
      SEDROCK_TRT_PAIR(15, 16, e2, t2, uy + uz, s15)
      SEDROCK_TRT_PAIR(17, 18, e2, t2, uy - uz, s17)
#undef SEDROCK_TRT_PAIR
    }
    for (int q = 0; q < kQ; ++q) store_line(dst + q * stride + chunk, out[q], p.stream_stores);
    if constexpr (kMeasure) {
      for (int i = 0; i < kLanes; ++i) {
        const std::uint8_t t = lat.tags[chunk + i];
        if (t & kInSample) {
          s.flux += p.axis == 0 ? uxs[i] : (p.axis == 1 ? uys[i] : uzs[i]);
          s.max_speed2 = std::max(s.max_speed2, uxs[i] * uxs[i] + uys[i] * uys[i] + uzs[i] * uzs[i]);
        }
        if (t & kInletLayer) s.rho_in += rhos[i];
        if (t & kOutletLayer) s.rho_out += rhos[i];
      }
    }
  }
#if defined(__SSE2__)
  if (p.stream_stores) _mm_sfence();  // the non-temporal stores are visible before the step ends
#endif
  return s;
}

// The step compiled for AVX-512 and AVX2 besides the baseline x86-64 (SSE2), picked at load time
// for the CPU it runs on (GCC's function multi-versioning): the collision vectorises across a
// chunk's 8 nodes, and a baseline build would otherwise leave half the speed unused.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SEDROCK_KERNEL_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEDROCK_KERNEL_CLONES
#endif

SEDROCK_KERNEL_CLONES BlockSums step_measured(const Lattice& lat, const double* __restrict src, double* __restrict dst,
                                              const StepParams& p, std::int64_t begin, std::int64_t end) {
  return step_range<true>(lat, src, dst, p, begin, end);
}

SEDROCK_KERNEL_CLONES void step_plain(const Lattice& lat, const double* __restrict src, double* __restrict dst,
                                      const StepParams& p, std::int64_t begin, std::int64_t end) {
  step_range<false>(lat, src, dst, p, begin, end);
}

}  // namespace

double auto_tau_plus(double hydraulic_radius_voxels, double length_voxels) {
  if (!(length_voxels > 0)) return kAutoTauMax;
  const double nu = kAutoTauFactor * hydraulic_radius_voxels * hydraulic_radius_voxels / length_voxels;
  if (!(nu < (kAutoTauMax - 0.5) / 3.0)) return kAutoTauMax;  // an infinite r_h (no solid) included
  return std::clamp(0.5 + 3.0 * nu, kAutoTauMin, kAutoTauMax);
}

std::int64_t stokes_memory_bytes(std::int64_t nodes, std::int64_t domain_voxels) {
  // two population buffers, 18 links, a tag, coordinates (3 int32) and the voxel map (int32)
  return nodes * (2 * kQ * 8 + 18 * 4 + 1 + 12) + domain_voxels * (4 + 1);
}

StokesResult solve_stokes(const LabelVolume& volume, int axis, const TransportBoundaries& b, const StokesOptions& o) {
  if (o.tau && (!(*o.tau > 0.5) || !std::isfinite(*o.tau)))
    throw InputError("flow.tau must be finite and above 0.5 (or auto)");
  if (!(o.magic > 0) || !std::isfinite(o.magic)) throw InputError("flow.magic must be finite and positive");
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance)) throw InputError("flow.tolerance must be finite and positive");
  if (o.check_every < 1) throw InputError("flow.check_every must be at least 1");
  if (o.max_steps < 1) throw InputError("flow.max_steps must be at least 1");
  if (b.reservoir_layers < 1 || b.reservoir_layers > 512)
    throw InputError("flow.reservoir_layers (times flow.refine) must be in 1..512");
  StokesResult r;
  r.magic = o.magic;
  const PoreGraph pg = build_pore_graph(volume, axis, b, b.reservoir_layers);
  r.percolates = pg.percolates;
  if (!pg.percolates) {
    r.converged = true;
    r.message = std::string("no connected pore path along ") + "xyz"[axis] + ": k = 0, nothing to solve";
    return r;
  }
  // Threads: as asked (every core by default), but at most one per 16,384 nodes: a step of a small
  // lattice is shorter than a thread's wake-up.
  const int nt = static_cast<int>(std::clamp<std::int64_t>(pg.node_count() / 16384, 1,
                                                           o.threads > 0 ? o.threads : omp_get_max_threads()));
  Lattice lat = build_lattice(pg, nt, o.seal_edges);
  r.nodes = lat.n;
  r.sample_nodes = pg.sample_nodes;
  r.hydraulic_radius_voxels = lat.hydraulic_radius;
  r.length_voxels = pg.dims[axis];
  r.tau_chosen = !o.tau;
  r.tau = o.tau ? *o.tau : auto_tau_plus(r.hydraulic_radius_voxels, double(r.length_voxels));
  r.tau_minus = 0.5 + o.magic / (r.tau - 0.5);
  const double nu = (r.tau - 0.5) / 3.0;
  StepParams p{1.0 / r.tau, 1.0 / r.tau_minus, {0, 0, 0}, axis, false};
  const double force = 1e-5;  // any value: the scheme is linear in F
  p.force[axis] = force;
  const std::int64_t n = lat.n;
  const std::int64_t n_blocks = (lat.stride + kBlock - 1) / kBlock;
  // Non-temporal stores skip reading the line they overwrite, a third of a step's traffic, but
  // leave the cache: worth it only when the two buffers are larger than the caches.
  p.stream_stores = 2.0 * kQ * 8.0 * double(lat.stride) > kStreamStoreBytes;
  std::vector<BlockSums> sums(static_cast<std::size_t>(n_blocks));
  const double L = static_cast<double>(pg.sample_length);
  const double sample_voxels = static_cast<double>(volume.lattice.count());
  const double layer_voxels = sample_voxels / L;

  double k_prev = std::numeric_limits<double>::quiet_NaN();
  double flux = 0, max_speed2 = 0, gradient = force;
  long step = 0;
  while (step < o.max_steps) {
    const bool measure = (step + 1) % o.check_every == 0 || step + 1 == o.max_steps;
    const double* src = lat.f.data();
    double* dst = lat.g.data();
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::int64_t blk = 0; blk < n_blocks; ++blk) {
      const std::int64_t b0 = blk * kBlock, b1 = std::min(lat.stride, b0 + kBlock);
      if (measure) sums[blk] = step_measured(lat, src, dst, p, b0, b1);
      else step_plain(lat, src, dst, p, b0, b1);
    }
    std::swap(lat.f, lat.g);
    ++step;
    if (!measure) continue;
    BlockSums t;
    for (const auto& s : sums) {
      t.flux += s.flux;
      t.rho_in += s.rho_in;
      t.rho_out += s.rho_out;
      t.max_speed2 = std::max(t.max_speed2, s.max_speed2);
    }
    flux = t.flux;
    max_speed2 = t.max_speed2;
    // The driving gradient across the sample: the body force, plus (between reservoirs) the mean
    // pressure drop between the sample's faces. The plane-averaged pressure in a reservoir rises
    // along the axis at the rate F (no solid there to hold the force), so each face's pressure is
    // its neighbouring reservoir layer's ± F/2.
    gradient = force;
    if (pg.pad > 0) {
      const double p_in = t.rho_in / layer_voxels / 3.0 + 0.5 * force;
      const double p_out = t.rho_out / layer_voxels / 3.0 - 0.5 * force;
      gradient = force + (p_in - p_out) / L;
    }
    const double q = flux / sample_voxels;
    const double k = nu * q / gradient;
    if (!std::isfinite(k)) {
      r.message = "the flow solve diverged (a non-finite velocity at step " + std::to_string(step) + ")";
      r.steps = step;
      r.residual = std::numeric_limits<double>::infinity();
      return r;
    }
    r.residual = std::isfinite(k_prev) ? std::abs(k - k_prev) / std::max(std::abs(k), 1e-300) : 1.0;
    k_prev = k;
    r.permeability_voxel2 = k;
    r.steps = step;
    const bool keep_going = !o.progress || o.progress(step, k, r.residual);
    if (r.residual < o.tolerance && k > 0) {
      r.converged = true;
      break;
    }
    if (!keep_going) {
      r.message = "stopped at step " + std::to_string(step);
      break;
    }
  }
  if (!r.converged && r.message.empty())
    r.message = "not converged after " + std::to_string(step) + " steps (residual " + std::to_string(r.residual) +
                ", tolerance " + std::to_string(o.tolerance) + ")";
  const double q = flux / sample_voxels;
  r.superficial_velocity = q / gradient;
  r.max_speed = std::sqrt(max_speed2) / gradient;
  if (o.keep_velocity && q != 0) {
    const auto& sd = volume.lattice.dims;
    r.velocity.assign(static_cast<std::size_t>(3 * volume.lattice.count()), 0.0f);
    const double* f = lat.f.data();
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::int64_t node = 0; node < n; ++node) {
      if (!(lat.tags[node] & kInSample)) continue;
      double j[3] = {0.5 * p.force[0], 0.5 * p.force[1], 0.5 * p.force[2]};
      for (int qd = 1; qd < kQ; ++qd)
        for (int a = 0; a < 3; ++a) j[a] += kC[qd][a] * f[qd * lat.stride + node];
      std::array<std::int64_t, 3> c{pg.coords[node][0], pg.coords[node][1], pg.coords[node][2]};
      c[axis] -= pg.pad;
      const std::int64_t v = (c[2] * sd[1] + c[1]) * sd[0] + c[0];
      for (int a = 0; a < 3; ++a) r.velocity[3 * v + a] = static_cast<float>(j[a] / q);
    }
  }
  return r;
}

}  // namespace sedrock::voxel
