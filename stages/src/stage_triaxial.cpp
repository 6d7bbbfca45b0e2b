// The reconstructed rock's triaxial test (stage_triaxial.hpp).
//
// Rules (docs/physics-choices.md, "Cement bonds"):
//  - sub-volume: grains whose centres lie in a central box, walls at the extremes of those grains;
//  - stiffness: sphere contacts kn = π R̄ E_c / 2 with E_c = (grain kn / 2) / 1 m, as
//    sedrock-biaxial --dim 3 derives them from the paper's 2D grains;
//  - geometry: the compaction's overlaps (softened DEM) are taken as force-free: each pair that
//    overlaps, or that the cement bridges, is bonded at zero force at its present separation, and
//    the contact that remains after a break pushes only beyond that overlap;
//  - when: by default the bonds are pending while the walls confine the specimen to P3 (its grains
//    frictional contacts), and cemented at that loaded state (cement grows in the buried rock);
//    `cement_at = "unloaded"` bonds them before the confinement instead;
//  - bonds: every overlapping pair (the interpenetration stands for pressure solution) and every
//    pair apart by at most max_bridge_gap_m whose neck (voxel::measure_neck) is solid on the line of
//    centres; area A = the neck's solid cross-section (for an overlapping pair at least its overlap
//    disk); springs kn_b = factor · kn · A / (π R̄²) (the paper's contact bond of area π R̄² as stiff
//    as a contact), kt_b = kn_b · kt / kn, in parallel with the contact's; strengths Sc·A, Ss·A
//    from the paper's Gaussians. Clay carries no load (rays end at clay; the image is cement only).
#include "sedrock/stages/section_picture.hpp"
#include "sedrock/stages/stage_triaxial.hpp"
#include "sedrock/stages/dem_config.hpp"
#include "sedrock/dem/stiffness_rules.hpp"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "sedrock/stages/compression_options.hpp"
#include "sedrock/stages/pack_measures.hpp"
#include "sedrock/stages/compression_run.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/pack_stats.hpp"
#include "sedrock/dem/specimen.hpp"
#include "sedrock/voxel/images.hpp"
#include "sedrock/voxel/measures.hpp"
#include "sedrock/voxel/necks.hpp"
#include "sedrock/voxel/rasterize.hpp"
#include "sedrock/voxel/sphere_index.hpp"
#include "sedrock/stages/value_checks.hpp"

namespace sedrock::app {

namespace fs = std::filesystem;

dem::Box triaxial_sub_volume(const TriaxialPlan& plan, const dem::Pack& pack) {
  const double inset = 0.5e-3;  // the walls', floor's and platen's loose zones (paper_layer's 0.5 mm)
  const dem::Box& b = pack.box;
  const double top = std::min(b.hi[2], dem::pack_top(pack));
  std::array<double, 3> avail{}, centre{};
  for (int a = 0; a < 2; ++a) {
    avail[std::size_t(a)] = b.extent(a) - (pack.periodic[std::size_t(a)] ? 0.0 : 2 * inset);
    centre[std::size_t(a)] = 0.5 * (b.lo[std::size_t(a)] + b.hi[std::size_t(a)]);
  }
  avail[2] = top - b.lo[2] - 2 * inset;
  centre[2] = 0.5 * (b.lo[2] + top);
  std::array<double, 3> size = plan.size_m;
  const double side = std::min({2e-3, avail[0], avail[1], avail[2] / 1.5});
  const double auto_size[3] = {side, side, 1.5 * side};
  double r_max = 0;
  for (const auto& g : pack.grains) r_max = std::max(r_max, g.r);
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (size[std::size_t(a)] <= 0) size[std::size_t(a)] = auto_size[a];
    if (size[std::size_t(a)] > avail[std::size_t(a)] * (1 + 1e-9) && plan.size_m[std::size_t(a)] > 0)
      throw dem::InputError("'triaxial.size_m': " + std::string(names[a]) + " extent " +
                            std::to_string(size[std::size_t(a)]) + " m does not fit in the compacted bed (" +
                            std::to_string(avail[std::size_t(a)]) + " m away from its walls, floor and platen)");
    if (!(size[std::size_t(a)] >= 6 * r_max))
      throw dem::InputError("'triaxial.size_m': the sub-volume (" + std::string(names[a]) + " extent " +
                            std::to_string(size[std::size_t(a)]) + " m) is too small for its grains (at least 6 Rmax = " +
                            std::to_string(6 * r_max) + " m a side); use a larger pack");
  }
  dem::Box s;
  for (std::size_t a = 0; a < 3; ++a) {
    s.lo[a] = centre[a] - 0.5 * size[a];
    s.hi[a] = centre[a] + 0.5 * size[a];
  }
  return s;
}

namespace {

/// The spheres within `reach` of `p` (centre distance < reach + their radius), except the pair's own
/// two (centred at `skip_a`, `skip_b`): the third grains near a neck.
std::vector<voxel::Sphere> near_spheres(const voxel::SphereIndex& index, const std::vector<voxel::Sphere>& spheres,
                                        double r_max, const dem::Vec3& p, double reach, const dem::Vec3& skip_a,
                                        const dem::Vec3& skip_b) {
  std::vector<std::uint32_t> ids;
  index.within({p.x(), p.y(), p.z()}, reach + r_max, ids);
  std::sort(ids.begin(), ids.end());  // in the pack's order, whatever the bins
  std::vector<voxel::Sphere> out;
  for (std::uint32_t n : ids) {
    const voxel::Sphere& sp = spheres[n];
    const dem::Vec3 c(sp.centre_m[0], sp.centre_m[1], sp.centre_m[2]);
    if ((c - skip_a).norm() < 1e-12 || (c - skip_b).norm() < 1e-12) continue;
    if ((c - p).norm() < reach + sp.radius_m) out.push_back(sp);
  }
  return out;
}

/// The sedrock-biaxial spec of the test on the bonded specimen in `out`.
RunSpec compression_spec(const TriaxialPlan& plan, const std::string& out, const dem::Box& box, double r_min,
                         double r_max, const dem::SystemConfig& system) {
  RunSpec spec;
  spec.out = out;
  spec.dimension = 3;
  spec.seed = plan.seed;
  spec.force = plan.force;
  spec.resume = fs::is_regular_file(out + "/checkpoint.bin");
  if (!spec.resume) spec.genesis_path = out + "/genesis.bin";
  spec.specimen.dimension = 3;
  spec.specimen.size_m = {box.extent(0), box.extent(1), box.extent(2)};
  spec.specimen.r_min_m = r_min;
  spec.specimen.r_max_m = r_max;
  spec.test = plan.test;
  spec.strengths = plan.strengths;
  spec.system = system;
  spec.grain_kn_N_m = plan.grain_kn_N_m;
  spec.grain_kt_N_m = plan.grain_kt_N_m;
  spec.damping = DampingMode::Local;
  spec.local_damping = plan.local_damping;
  spec.checkpoint_every = plan.checkpoint_every;
  spec.checkpoint_every_wall_s = plan.checkpoint_every_wall_s;
  spec.progress_every = plan.progress_every;
  spec.max_strain_given = plan.test.max_strain > 0;
  return spec;
}

}  // namespace

TriaxialPlan read_triaxial_plan(Config& c, int threads, std::uint64_t seed, long checkpoint_every,
                                double checkpoint_every_wall_s, bool force, double voxel_m) {
  TriaxialPlan p;
  const auto size = c.numbers("triaxial.size_m", {0, 0, 0});
  if (size.size() != 3) throw dem::InputError("'triaxial.size_m' must hold 3 numbers (x, y, z in m; 0: automatic)");
  for (int a = 0; a < 3; ++a) {
    require_nonneg(size[std::size_t(a)], "triaxial.size_m");
    p.size_m[std::size_t(a)] = size[std::size_t(a)];
  }
  p.density_kg_m3 = c.number("triaxial.density_kg_m3", p.density_kg_m3);
  p.grain_kn_N_m = c.number("triaxial.grain_kn_N_m", p.grain_kn_N_m);
  p.grain_kt_N_m = c.number("triaxial.grain_kt_N_m", p.grain_kt_N_m);
  p.friction = c.number("triaxial.friction", p.friction);
  p.local_damping = c.number("triaxial.local_damping", p.local_damping);
  p.max_bridge_gap_m = c.number("triaxial.max_bridge_gap_m", p.max_bridge_gap_m);
  p.bond_stiffness_factor = c.number("triaxial.bond_stiffness_factor", p.bond_stiffness_factor);
  p.cement_at = c.string("triaxial.cement_at", p.cement_at);
  p.contact = read_contact(c, "triaxial.contact");
  if (p.cement_at != "confined" && p.cement_at != "unloaded")
    throw dem::InputError("'triaxial.cement_at' must be confined or unloaded, got '" + p.cement_at + "'");
  require_positive(p.density_kg_m3, "triaxial.density_kg_m3");
  require_positive(p.grain_kn_N_m, "triaxial.grain_kn_N_m");
  require_positive(p.grain_kt_N_m, "triaxial.grain_kt_N_m");
  require_nonneg(p.friction, "triaxial.friction");
  if (!(p.local_damping >= 0 && p.local_damping < 1)) throw dem::InputError("'triaxial.local_damping' must lie in [0, 1)");
  require_nonneg(p.max_bridge_gap_m, "triaxial.max_bridge_gap_m");
  require_positive(p.bond_stiffness_factor, "triaxial.bond_stiffness_factor");
  auto& st = p.strengths;
  st.normal_mean_pa = c.number("triaxial.normal_strength_mean_pa", st.normal_mean_pa);
  st.normal_sd_pa = c.number("triaxial.normal_strength_sd_pa", st.normal_sd_pa);
  st.shear_mean_pa = c.number("triaxial.shear_strength_mean_pa", st.shear_mean_pa);
  st.shear_sd_pa = c.number("triaxial.shear_strength_sd_pa", st.shear_sd_pa);
  require_positive(st.normal_mean_pa, "triaxial.normal_strength_mean_pa");
  require_nonneg(st.normal_sd_pa, "triaxial.normal_strength_sd_pa");
  require_positive(st.shear_mean_pa, "triaxial.shear_strength_mean_pa");
  require_nonneg(st.shear_sd_pa, "triaxial.shear_strength_sd_pa");
  auto& t = p.test;
  t.confining_stress_pa = c.number("triaxial.confining_stress_pa", 28e6);
  require_positive(t.confining_stress_pa, "triaxial.confining_stress_pa");
  t.strain_rate_per_s = c.number("triaxial.strain_rate_per_s", 2.0);
  require_positive(t.strain_rate_per_s, "triaxial.strain_rate_per_s");
  t.max_strain = c.number("triaxial.max_strain", 0.0);
  if (!std::isfinite(t.max_strain) || t.max_strain < 0 || t.max_strain >= 0.5)
    throw dem::InputError("'triaxial.max_strain' must lie in [0, 0.5) (0: automatic)");
  t.no_peak_strain = c.number("triaxial.no_peak_strain", 0.03);
  require_positive(t.no_peak_strain, "triaxial.no_peak_strain");
  t.servo_max_speed_m_s = c.number("triaxial.servo_max_speed_m_s", t.servo_max_speed_m_s);
  require_positive(t.servo_max_speed_m_s, "triaxial.servo_max_speed_m_s");
  t.sample_every = c.integer("triaxial.sample_every", 50);
  if (t.sample_every < 1) throw dem::InputError("'triaxial.sample_every' must be >= 1");
  p.voxel_m = voxel_m;
  p.threads = threads;
  p.seed = seed;
  p.checkpoint_every = checkpoint_every >= 0 ? checkpoint_every : p.checkpoint_every;
  p.checkpoint_every_wall_s = checkpoint_every_wall_s >= 0 ? checkpoint_every_wall_s : 0;
  p.force = force;
  return p;
}

namespace {

/// The specimen: the grains centred in the sub-volume (periodic images included), the walls'
/// box touching its outermost grains, and its radii.
struct SpecimenCut {
  dem::Pack pack;
  dem::Box box;
  double r_min = 1e300, r_max = 0, r_bar = 0;
  std::size_t n = 0;
};

SpecimenCut cut_specimen(const dem::Pack& compacted, const dem::Box& sub) {
  const dem::Pack imaged = dem::with_periodic_images(compacted);
  SpecimenCut c;
  dem::Pack& spec_pack = c.pack;
  spec_pack.dimension = 3;
  spec_pack.has_box = true;
  spec_pack.seed = compacted.seed;
  double& r_min = c.r_min;
  double& r_max = c.r_max;
  double r_sum = 0;
  dem::Box& box = c.box;
  for (std::size_t a = 0; a < 3; ++a) {
    box.lo[a] = 1e300;
    box.hi[a] = -1e300;
  }
  for (const auto& g : imaged.grains) {
    const double x[3] = {g.x, g.y, g.z};
    bool inside = true;
    for (std::size_t a = 0; a < 3; ++a) inside = inside && x[a] >= sub.lo[a] && x[a] < sub.hi[a];
    if (!inside) continue;
    spec_pack.grains.push_back(g);
    r_min = std::min(r_min, g.r);
    r_max = std::max(r_max, g.r);
    r_sum += g.r;
    for (std::size_t a = 0; a < 3; ++a) {
      box.lo[a] = std::min(box.lo[a], x[a] - g.r);
      box.hi[a] = std::max(box.hi[a], x[a] + g.r);
    }
  }
  const std::size_t n = c.n = spec_pack.grains.size();
  if (n < 20) throw dem::InputError("'triaxial.size_m': the sub-volume holds only " + std::to_string(n) + " grains");
  spec_pack.box = box;
  c.r_bar = r_sum / double(n);

  return c;
}

/// The test's system: sphere contacts at the real 3D stiffness (sedrock-biaxial --dim 3's rule),
/// the step of the stiffest bonded pair.
dem::SystemConfig triaxial_system_config(const TriaxialPlan& plan, const SpecimenCut& cut) {
  const double r_min = cut.r_min, r_max = cut.r_max, r_bar = cut.r_bar;
  dem::SystemConfig sc;
  sc.dimension = 3;
  sc.gravity_m_s2 = dem::Vec3::Zero();
  auto& m = sc.material;
  m.density_kg_m3 = plan.density_kg_m3;
  const dem::ContactSprings springs = dem::contact_springs_from_2d_grains(3, plan.grain_kn_N_m, plan.grain_kt_N_m, r_bar);
  m.kn_N_m = springs.kn_N_m;
  m.kt_N_m = springs.kt_N_m;
  m.friction = plan.friction;
  const double m_min = plan.density_kg_m3 * 4.0 / 3.0 * M_PI * r_min * r_min * r_min;
  // A bond's springs act beside the contact's; a neck is at most π Rmax² (its rays end at the
  // smaller radius), so a pair is at most (1 + factor (Rmax/R̄)²) kn stiff.
  const double k_max = m.kn_N_m * (1 + plan.bond_stiffness_factor * (r_max / r_bar) * (r_max / r_bar));
  sc.contact = plan.contact;  // the law of unbonded contacts ([triaxial.contact]); bonds stay linear
  sc.dt_s = dem::compression_time_step_s(m, sc.contact, r_min, m_min, k_max);
  sc.skin_m = 0.2 * r_max;
  sc.threads = plan.threads;
  sc.allow_large_dt = plan.force;

  return sc;
}

/// The cemented image of the specimen: stage 3's Eq. 16 (its ξ, ζ, κ) over the specimen's box,
/// written as specimen_labels.tif and a section.
voxel::LabelVolume cemented_specimen_image(const TriaxialPlan& plan, const dem::Pack& compacted,
                                           const voxel::CementParams& cement, const std::vector<voxel::Sphere>& spheres,
                                           const SpecimenCut& cut, const std::string& out) {
  const dem::Box& box = cut.box;
  const std::size_t n = cut.n;
  const voxel::VoxelLattice lattice = voxel::make_lattice(voxel::Box3{box.lo, box.hi}, plan.voxel_m);
  std::cerr << "[triaxial] " << n << " grains in " << box.extent(0) * 1e3 << " x " << box.extent(1) * 1e3 << " x "
            << box.extent(2) * 1e3 << " mm; cement image " << lattice.dims[0] << "x" << lattice.dims[1] << "x"
            << lattice.dims[2] << " voxels\n";
  voxel::LabelGrid grid = voxel::rasterize_spheres(spheres, lattice);
  std::vector<voxel::Sphere> originals;
  for (const auto& g : compacted.grains) originals.push_back({{g.x, g.y, g.z}, g.r});
  const voxel::CementGeometry geometry(spheres, power_cell_domain(compacted), lattice.covered_box(),
                                       voxel::mean_radius_m(originals));
  voxel::apply_cement(grid, geometry, cement);
  voxel::LabelVolume vol = grid.to_volume();
  voxel::write_tiff(out + "/specimen_labels.tif", vol);
  app::write_middle_section(out + "/specimen_section_xz.png", vol, 1, "triaxial specimen, cemented");

  return vol;
}

/// A pair to bond: grains i, j (indices), the gap (< 0: an overlap), the neck's areas (m²).
struct Candidate {
  int i, j;
  double gap_m, area_m2, cement_m2, grain_m2;
};
struct BondCandidates {
  std::vector<Candidate> bonds;
  long overlapping = 0, overlap_no_cement = 0, across_gap = 0, gap_pairs = 0;
  double overlap_sum = 0;
};

/// Bonds: each pair that overlaps, or whose neck the cement closes across a gap.
BondCandidates cement_bond_candidates(const TriaxialPlan& plan, dem::System& sys, const voxel::LabelVolume& vol,
                                      const std::vector<voxel::Sphere>& spheres, double r_max) {
  const voxel::SphereIndex index(spheres, 2 * r_max);
  BondCandidates out;
  std::vector<Candidate>& bonds = out.bonds;
  long& overlapping = out.overlapping;
  long& overlap_no_cement = out.overlap_no_cement;
  long& across_gap = out.across_gap;
  long& gap_pairs = out.gap_pairs;
  double& overlap_sum = out.overlap_sum;
  for (const auto& [i, j] : sys.pairs_within_gap(plan.max_bridge_gap_m)) {
    const dem::Vec3 xa = sys.position_m(i), xb = sys.position_m(j);
    const double ra = sys.radius_m(i), rb = sys.radius_m(j);
    const double d = (xb - xa).norm(), ov = ra + rb - d;
    const voxel::Sphere a{{xa.x(), xa.y(), xa.z()}, ra}, b{{xb.x(), xb.y(), xb.z()}, rb};
    const double t = std::clamp((d * d + ra * ra - rb * rb) / (2 * d), 0.0, d);
    const dem::Vec3 p0 = xa + t * (xb - xa) / d;
    const voxel::Neck neck = voxel::measure_neck(vol, a, b, near_spheres(index, spheres, r_max, p0, std::min(ra, rb), xa, xb));
    double area = neck.area_m2;
    if (ov > 0) {
      ++overlapping;
      overlap_sum += ov;
      area = std::max(area, M_PI * std::max(0.0, ra * ra - t * t));  // at least the overlap disk
      if (neck.cement_area_m2 <= 0) ++overlap_no_cement;
    } else {
      ++gap_pairs;
      if (!(neck.bridged && neck.area_m2 > 0)) continue;
      ++across_gap;
    }
    bonds.push_back({i, j, -ov, area, neck.cement_area_m2, neck.grain_area_m2});
  }
  if (bonds.empty()) throw dem::SimulationError("triaxial: no pair of the specimen is bonded");
  return out;
}

/// The bonded specimen of the cemented rock: its image, its bonds (bonds_geometry.csv), and
/// genesis.bin and genesis.json (written last: the genesis is complete).
void build_cemented_genesis(const TriaxialPlan& plan, const dem::Pack& compacted, const voxel::CementParams& cement,
                            const dem::Box& sub, const SpecimenCut& cut, const dem::SystemConfig& sc,
                            const std::string& out) {
  const dem::Pack& spec_pack = cut.pack;
  const dem::Box& box = cut.box;
  const double r_max = cut.r_max, r_bar = cut.r_bar;
  const std::size_t n = cut.n;
  const auto& m = sc.material;
  const std::string genesis = out + "/genesis.bin";
  app::Stopwatch clock;
  std::unique_ptr<tbb::global_control> tbb_threads;
  if (plan.threads > 0)
    tbb_threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, plan.threads);
  const auto spheres = spheres_of(compacted);
  const voxel::LabelVolume vol = cemented_specimen_image(plan, compacted, cement, spheres, cut, out);
  const double image_porosity = voxel::porosity(vol);
  dem::System sys = dem::specimen_from_pack(spec_pack, sc, 1.0);
  const BondCandidates found = cement_bond_candidates(plan, sys, vol, spheres, r_max);
  const std::vector<Candidate>& bonds = found.bonds;
  const long overlapping = found.overlapping, overlap_no_cement = found.overlap_no_cement, across_gap = found.across_gap,
             gap_pairs = found.gap_pairs;
  const double overlap_sum = found.overlap_sum;
  long redraws = 0;
  const auto draws = dem::draw_bond_strengths(plan.strengths, plan.seed + 7919, bonds.size(), &redraws);
  std::ostringstream csv;
  csv.precision(9);
  csv << "# cement bonds of the reconstructed rock: gap < 0 is an overlap taken as force-free; area = the neck's solid "
         "cross-section (m^2)\nbond,grain_a,grain_b,gap_m,area_m2,cement_area_m2,grain_area_m2,kn_N_m,kt_N_m\n";
  double area_sum = 0, cement_sum = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const auto& c = bonds[k];
    dem::System::BondSpec b;
    b.normal_strength_pa = draws[k].first;
    b.shear_strength_pa = draws[k].second;
    b.area_m2 = c.area_m2;
    b.kn_N_m = plan.bond_stiffness_factor * m.kn_N_m * c.area_m2 / (M_PI * r_bar * r_bar);
    b.kt_N_m = b.kn_N_m * m.kt_N_m / m.kn_N_m;
    b.force_free = true;
    b.pending = plan.cement_at == "confined";
    sys.add_bond(c.i, c.j, b);
    area_sum += c.area_m2;
    cement_sum += c.cement_m2;
    csv << k << ',' << sys.id(c.i) << ',' << sys.id(c.j) << ',' << c.gap_m << ',' << c.area_m2 << ',' << c.cement_m2
        << ',' << c.grain_m2 << ',' << b.kn_N_m << ',' << b.kt_N_m << '\n';
  }
  dem::write_file_atomic(out + "/bonds_geometry.csv", csv.str());
  sys.refresh_forces();
  sys.set_producer("sedrock-biaxial/3d-genesis");
  const double nb = double(bonds.size());
  const Json g{{"n_grains", n},
               {"n_bonds", bonds.size()},
               {"bonds_per_grain", nb / double(n)},
               {"bonded_in_contact", overlapping},
               {"bonded_across_gap", across_gap},
               {"pairs_apart_considered", gap_pairs},
               {"overlapping_without_cement", overlap_no_cement},
               {"strength_redraws", redraws},
               {"porosity", image_porosity},
               {"porosity_rule", "voxel porosity of the cemented specimen image"},
               {"mean_overlap_m", overlapping ? overlap_sum / double(overlapping) : 0.0},
               {"mean_bond_area_m2", area_sum / nb},
               {"mean_bond_radius_m", std::sqrt(area_sum / nb / M_PI)},
               {"cement_fraction_of_bond_area", area_sum > 0 ? cement_sum / area_sum : 0.0},
               {"contact_kn_N_m", m.kn_N_m},
               {"contact", contact_json(plan.contact)},
               {"bond_stiffness_factor", plan.bond_stiffness_factor},
               {"cement_at", plan.cement_at},
               {"xi", cement.xi},
               {"zeta", cement.zeta},
               {"kappa", cement.kappa},
               {"voxel_m", plan.voxel_m},
               {"sub_volume_m", {sub.lo[0], sub.hi[0], sub.lo[1], sub.hi[1], sub.lo[2], sub.hi[2]}},
               {"box_m", {box.lo[0], box.hi[0], box.lo[1], box.hi[1], box.lo[2], box.hi[2]}},
               {"genesis_seconds", clock.seconds()}};
  sys.save_checkpoint(genesis);
  dem::write_file_atomic(out + "/genesis.json", g.dump(2) + "\n");  // last: the genesis is complete
  std::cerr << "[triaxial] " << bonds.size() << " bonds (" << nb / double(n) << " per grain; " << overlapping
            << " overlapping, " << across_gap << " across a gap), mean neck radius "
            << std::sqrt(area_sum / nb / M_PI) * 1e6 << " um, cement " << (area_sum > 0 ? cement_sum / area_sum : 0.0)
            << " of the bond area\n";
}

}  // namespace

Json run_triaxial(const TriaxialPlan& plan, const dem::Pack& compacted, const voxel::CementParams& cement,
                  const std::string& out) {
  if (compacted.dimension != 3) throw dem::InputError("triaxial: needs the 3D compacted pack");
  make_output_dir(out, fs::is_regular_file(out + "/checkpoint.bin"));  // resumed: keep what it holds
  const dem::Box sub = triaxial_sub_volume(plan, compacted);
  const SpecimenCut cut = cut_specimen(compacted, sub);
  const dem::SystemConfig sc = triaxial_system_config(plan, cut);
  if (!fs::is_regular_file(out + "/genesis.bin") && !fs::is_regular_file(out + "/checkpoint.bin"))
    build_cemented_genesis(plan, compacted, cement, sub, cut, sc, out);
  if (!fs::is_regular_file(out + "/genesis.json"))
    throw dem::InputError("triaxial: '" + out + "' holds genesis.bin without genesis.json; remove the folder to build it again");
  return run_compression(compression_spec(plan, out, cut.box, cut.r_min, cut.r_max, sc));
}

}  // namespace sedrock::app
