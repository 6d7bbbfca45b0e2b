// Writing sedrock-biaxial's files and pictures.
#include "sedrock/stages/compression_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "sedrock/stages/plot.hpp"
#include "sedrock/analysis/stress_strain.hpp"
#include "sedrock/dem/atomic_file.hpp"
#include "sedrock/dem/crack_io.hpp"
#include "sedrock/dem/vtk_io.hpp"

namespace sedrock::app {

dem::Box box_from_walls(const dem::System& sys) {
  dem::Box b;
  const int nd = sys.config().dimension;
  for (int a = 0; a < nd; ++a) {
    b.lo[std::size_t(a)] = sys.wall_point_m(2 * a)[a];
    b.hi[std::size_t(a)] = sys.wall_point_m(2 * a + 1)[a];
  }
  return b;
}

void write_stress_strain_csv(const std::string& path, const std::vector<dem::StressStrainSample>& samples) {
  std::ostringstream o;
  o << std::setprecision(10);
  o << "step,time_s,axial_strain,lateral_strain,volumetric_strain,sigma1_pa,sigma3_pa,q_pa,broken_bonds,broken_tension,"
       "broken_shear\n";
  for (const auto& s : samples)
    o << s.step << ',' << s.time_s << ',' << s.axial_strain << ',' << s.lateral_strain << ',' << s.volumetric_strain << ','
      << s.sigma1_pa << ',' << s.sigma3_pa << ',' << s.q_pa << ',' << s.broken << ',' << s.broken_tension << ','
      << s.broken_shear << '\n';
  dem::write_file_atomic(path, o.str());
}

void write_bonds_csv(const std::string& path, const dem::System& sys) {
  std::ostringstream o;
  o << std::setprecision(10);
  o << "# contact bonds: strengths in Pa (force limit = strength x area), state intact|tension|shear|pending\n"
    << "bond,grain_a,grain_b,normal_strength_pa,shear_strength_pa,area_m2,state,break_step\n";
  const auto& b = sys.bonds();
  // Strengths back in Pa: force limit / area, both in solver units → the ratio is a stress in
  // solver units; convert with the force and length scales.
  const double stress_unit = sys.scales().force_N() / (sys.scales().length_m * sys.scales().length_m);
  std::vector<std::int64_t> id_by_tag(sys.size(), 0);
  for (std::size_t i = 0; i < sys.size(); ++i) id_by_tag[std::size_t(sys.particles().tag[i])] = sys.particles().id[i];
  for (std::size_t k = 0; k < b.size(); ++k) {
    const double area = b.constants[k].area;  // solver units
    const double area_m2 = sys.bond_area_m2(int(k));
    const char* st = b.state[k] == 0 ? "intact" : b.state[k] == 1 ? "tension" : b.state[k] == 2 ? "shear" : "pending";
    o << k << ',' << id_by_tag[std::size_t(b.tag_a[k])] << ',' << id_by_tag[std::size_t(b.tag_b[k])] << ','
      << b.constants[k].normal_strength_force / area * stress_unit << ','
      << b.constants[k].shear_strength_force / area * stress_unit << ',' << area_m2 << ',' << st << ','
      << b.break_step[k] << '\n';
  }
  dem::write_file_atomic(path, o.str());
}

void write_cracks(const std::string& path, const dem::CompressionTest& test, const dem::Box& box0, int nd) {
  dem::CrackRecord rec;
  rec.dimension = nd;
  rec.has_box = true;
  rec.box = box0;
  rec.n_bonds = test.bonds_at_loading_start();
  long id = 0;
  for (const auto& c : test.cracks()) {
    dem::Crack k;
    k.id = id++;
    k.step = c.event.step;
    k.axial_strain = c.axial_strain;
    k.x_m = c.event.point_m;
    k.normal = c.event.normal;
    if (nd == 2) {
      k.x_m.z() = 0;
      k.normal.z() = 0;
      k.normal.normalize();
    }
    k.length_m = c.length_m;
    k.mode = c.event.mode == dem::BondBreak::Tension ? dem::CrackMode::Tension : dem::CrackMode::Shear;
    k.grain_a = c.grain_a;
    k.grain_b = c.grain_b;
    for (int a = 0; a < nd; ++a) {
      rec.box.lo[std::size_t(a)] = std::min(rec.box.lo[std::size_t(a)], k.x_m[a]);
      rec.box.hi[std::size_t(a)] = std::max(rec.box.hi[std::size_t(a)], k.x_m[a]);
    }
    rec.cracks.push_back(k);
  }
  dem::write_cracks_csv(path, rec);
}

void write_snapshot(const std::string& path, const dem::System& sys, const dem::Box& box) {
  const dem::Pack pack = sys.to_pack(box);  // in tag order: index = tag
  std::vector<dem::VtpBond> bonds;
  const auto& b = sys.bonds();
  for (std::size_t k = 0; k < b.size(); ++k)
    bonds.push_back(dem::VtpBond{std::size_t(b.tag_a[k]), std::size_t(b.tag_b[k]), int(b.state[k])});
  dem::write_vtp(path, pack, bonds);
}

void plot_stress_strain(const std::string& path, const dem::CompressionTest& test, double strain_at_peak) {
  std::vector<double> e, s1, s3, q, br;
  const double nb = std::max<double>(1, double(test.bonds_at_loading_start()));
  for (const auto& s : test.samples()) {
    e.push_back(100 * s.axial_strain);
    s1.push_back(s.sigma1_pa / 1e6);
    s3.push_back(s.sigma3_pa / 1e6);
    q.push_back(s.q_pa / 1e6);
    br.push_back(100 * double(s.broken) / nb);
  }
  Plot p(900, 600);
  p.title("Compression test (Fig. 15): stresses against axial strain").x_label("axial strain (%)").y_label("stress (MPa)");
  p.add_series("sigma1 (axial)", e, s1).colour = colours::blue;
  p.add_series("sigma3 (lateral)", e, s3).colour = colours::green;
  p.add_series("q = sigma1 - sigma3", e, q).colour = colours::red;
  if (strain_at_peak > 0) p.vline(100 * strain_at_peak, "peak", colours::grey);
  p.vline(0.614, "paper's peak 0.614%", colours::orange);
  // The paper's σ̄ at its ten states (from its Eqs. 18-19, issue 19) times this run's largest σ1.
  const double s1max = s1.empty() ? 0 : *std::max_element(s1.begin(), s1.end());
  std::vector<double> pe, ps, pb;
  for (std::size_t k = 0; k < 10; ++k) {
    pe.push_back(100 * analysis::kPaperStrains[k]);
    ps.push_back(analysis::kPaperSigmaBar[k] * s1max);
    pb.push_back(analysis::kPaperSigmaBar[k]);
  }
  auto& pts = p.add_series("paper's sigma1/peak (Eqs. 18-19) x this peak", pe, ps);
  pts.colour = colours::orange;
  pts.draw_line = false;
  pts.marker = Marker::Square;
  p.write(path);
  // Fig. 15 normalized: σ̄ = σ1 / max σ1 around the peak, with the paper's ten points.
  {
    Plot n(900, 600);
    n.title("Fig. 15 normalized: sigma1 / max sigma1 against axial strain").x_label("axial strain (%)")
        .y_label("sigma1 / max sigma1");
    n.x_range(0.35, 0.8).y_range(0.6, 1.02);
    std::vector<double> ex, bx;
    for (std::size_t k = 0; k < e.size(); ++k)
      if (e[k] >= 0.35 && e[k] <= 0.8 && s1max > 0) {
        ex.push_back(e[k]);
        bx.push_back(s1[k] / s1max);
      }
    n.add_series("sedrock", ex, bx).colour = colours::blue;
    auto& pp = n.add_series("paper (Eqs. 18-19 at its Figs. 18-19 states)", pe, pb);
    pp.colour = colours::orange;
    pp.draw_line = false;
    pp.marker = Marker::Square;
    n.write(path.substr(0, path.size() - 4) + "_normalized.png");
  }
  Plot d(900, 600);
  d.title("Damage DP = broken bonds / bonds (Fig. 22)").x_label("axial strain (%)").y_label("broken bonds (%)");
  d.add_series("sedrock", e, br).colour = colours::red;
  d.hline(7.5, "paper: about 7.5% at 0.714%", colours::orange);
  d.vline(0.714, "", colours::orange);
  const std::string dpath = path.substr(0, path.size() - 4) + "_damage.png";
  d.write(dpath);
}

void plot_crack_map(const std::string& path, const dem::CompressionTest& test, const dem::Box& box, double strain,
                    const std::string& title) {
  const double w = box.extent(0), h = box.extent(1);
  const int ph = 900, pw = std::max(200, int(std::lround(ph * w / h)));
  Canvas c(pw + 40, ph + 100);
  std::vector<MapSegment> segs;
  long n = 0;
  for (const auto& k : test.cracks()) {
    if (k.axial_strain > strain) continue;
    ++n;
    // The crack lies normal to the line of centres: direction (-ny, nx).
    const double cx = k.event.point_m.x(), cy = k.event.point_m.y();
    const double dx = -k.event.normal.y() * k.length_m / 2, dy = k.event.normal.x() * k.length_m / 2;
    segs.push_back(MapSegment{cx - dx, cy - dy, cx + dx, cy + dy,
                              k.event.mode == dem::BondBreak::Tension ? colours::red : colours::blue});
  }
  const double px_per_m = draw_segment_map(c, 20, 40, 20 + pw, 40 + ph, {box.lo[0], box.hi[0], box.lo[1], box.hi[1]}, segs, 2.0);
  std::ostringstream t;
  t << title << ": " << n << " cracks";
  c.text(20, 10, t.str(), colours::black, Canvas::fit_scale(t.str(), 1.5, pw));
  const std::vector<LegendEntry> legend{{"tension", colours::red}, {"shear", colours::blue}};
  draw_legend(c, 20, 40 + ph + 12, legend, 1.2);
  draw_scale_bar(c, 40 + legend_size(legend, 1.2)[0], 40 + ph + 24, px_per_m, pw / 3.0, 1.2);
  c.write(path);
}

void plot_crack_clusters(const std::string& path, const std::vector<analysis::ClusterPoint>& curve,
                         std::optional<std::size_t> onset) {
  std::vector<double> f, big, med, mx;
  for (const auto& p : curve) {
    f.push_back(100 * p.broken_fraction);
    big.push_back(double(p.largest));
    med.push_back(p.null_median);
    mx.push_back(double(p.null_max));
  }
  Plot p(900, 600);
  p.title("Coalescence (Fig. 17 text): largest cluster of cracks sharing a grain").x_label("broken bonds (%)")
      .y_label("cracks in the largest cluster");
  auto& r = p.add_series("the record", f, big);
  r.colour = colours::red;
  r.marker = Marker::Disc;
  r.marker_size = 3;
  p.add_series("random bonds, median of 20 draws", f, med).colour = colours::grey;
  auto& m = p.add_series("random bonds, largest of 20 draws", f, mx);
  m.colour = colours::black;
  m.line_width = 1.0;
  // Vertical marks as legend entries (a mark's own label can hide under the legend).
  const double top = std::max(*std::max_element(big.begin(), big.end()), *std::max_element(mx.begin(), mx.end()));
  auto& pm = p.add_series("paper: coalescence at about 2.5% broken", {2.5, 2.5}, {0.0, top});
  pm.colour = colours::orange;
  pm.line_width = 1.5;
  if (onset) {
    const double x = 100 * curve[*onset].broken_fraction;
    auto& om = p.add_series("onset: above every draw from here on", {x, x}, {0.0, top});
    om.colour = colours::blue;
    om.line_width = 1.5;
  }
  p.write(path);
}

void plot_specimen(const std::string& path, const dem::System& sys, const dem::Box& box) {
  const dem::Pack pk = sys.to_pack(box);
  std::unordered_map<std::int64_t, std::size_t> at;
  for (std::size_t i = 0; i < pk.grains.size(); ++i) at[pk.grains[i].id] = i;
  const double w = box.extent(0), h = box.extent(1);
  const int ph = 900, pw = std::max(200, int(std::lround(ph * w / h)));
  Canvas c(pw + 40, ph + 100);
  const double sx = pw / w, sy = ph / h;
  auto px = [&](double x) { return 20 + (x - box.lo[0]) * sx; };
  auto py = [&](double y) { return 40 + ph - (y - box.lo[1]) * sy; };
  for (const auto& g : pk.grains) c.disc(px(g.x), py(g.y), std::max(1.0, g.r * sx), colours::light_grey);
  long bonds = 0;
  for (std::size_t b = 0; b < sys.bond_count(); ++b) {
    if (!sys.bonds().intact(b)) continue;
    const auto ia = at.find(sys.bond_grain_id(int(b), 0)), ib = at.find(sys.bond_grain_id(int(b), 1));
    if (ia == at.end() || ib == at.end()) continue;
    const auto& ga = pk.grains[ia->second];
    const auto& gb = pk.grains[ib->second];
    c.line(px(ga.x), py(ga.y), px(gb.x), py(gb.y), colours::black, 1.0);
    ++bonds;
  }
  c.rect(19, 39, 20 + pw, 40 + ph, colours::black);
  std::ostringstream t;
  t << "Specimen (Fig. 13): " << pk.grains.size() << " disks, " << bonds << " intact bonds";
  c.text(20, 10, t.str(), colours::black, Canvas::fit_scale(t.str(), 1.5, pw));
  const std::vector<LegendEntry> legend{{"grain", colours::light_grey}, {"bond", colours::black}};
  draw_legend(c, 20, 40 + ph + 12, legend, 1.2);
  draw_scale_bar(c, 60 + legend_size(legend, 1.2)[0], 40 + ph + 24, sx, pw / 3.0, 1.2);
  c.write(path);
}

void plot_shear_band(const std::string& path, const dem::Pack& start, const dem::Pack& end, const dem::Box& b0,
                     const dem::Box& b1, const dem::CompressionTest& test, double strain_at_peak) {
  const std::size_t n = std::min(start.grains.size(), end.grains.size());
  // Affine map of the box: x -> lo1 + (x - lo0) * ext1/ext0 per axis.
  std::vector<double> u(n, 0);
  double umax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& g0 = start.grains[i];
    const auto& g1 = end.grains[i];
    const double ax = b1.lo[0] + (g0.x - b0.lo[0]) * b1.extent(0) / b0.extent(0);
    const double ay = b1.lo[1] + (g0.y - b0.lo[1]) * b1.extent(1) / b0.extent(1);
    u[i] = std::hypot(g1.x - ax, g1.y - ay);
  }
  std::vector<double> sorted = u;
  std::sort(sorted.begin(), sorted.end());
  umax = sorted.empty() ? 1 : sorted[std::size_t(0.98 * double(sorted.size() - 1))];
  if (!(umax > 0)) umax = 1;
  const double w = b0.extent(0), h = b0.extent(1);
  const int ph = 900, pw = std::max(200, int(std::lround(ph * w / h)));
  const int bar_w = 130;
  Canvas c(pw + 40 + bar_w, ph + 100);
  const double sx = pw / w, sy = ph / h;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& g = end.grains[i];
    c.disc(20 + (g.x - b0.lo[0]) * sx, 40 + ph - (g.y - b0.lo[1]) * sy, std::max(1.0, g.r * sx),
           colours::ramp(std::min(1.0, u[i] / umax)));
  }
  for (const auto& k : test.cracks()) {
    if (k.axial_strain <= strain_at_peak) continue;
    const double cx = k.event.point_m.x(), cy = k.event.point_m.y();
    const double dx = -k.event.normal.y() * k.length_m / 2, dy = k.event.normal.x() * k.length_m / 2;
    c.line(20 + (cx - dx - b0.lo[0]) * sx, 40 + ph - (cy - dy - b0.lo[1]) * sy, 20 + (cx + dx - b0.lo[0]) * sx,
           40 + ph - (cy + dy - b0.lo[1]) * sy, colours::black, 2.0);
  }
  c.rect(19, 39, 20 + pw, 40 + ph, colours::black);
  std::ostringstream t;
  t << "Shear band (Fig. 16): non-affine displacement, post-peak cracks black";
  c.text(20, 10, t.str(), colours::black, Canvas::fit_scale(t.str(), 1.5, pw + bar_w));
  draw_colour_bar(c, 40 + pw, 70, 40 + pw + 20, 40 + ph, 0, umax * 1e6, AxisScale::Linear,
                  "|u| (µm), 98th pct", 1.2);
  draw_legend(c, 20, 40 + ph + 12, {{"post-peak crack", colours::black}}, 1.2);
  draw_scale_bar(c, 60 + legend_size({{"post-peak crack", colours::black}}, 1.2)[0], 40 + ph + 24, sx, pw / 3.0, 1.2);
  c.write(path);
}

}  // namespace sedrock::app
