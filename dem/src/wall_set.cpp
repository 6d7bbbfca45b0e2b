// The walls of a run (wall_set.hpp): their histories, candidates, areas and motion.
#include "sedrock/dem/wall_set.hpp"

#include <cmath>

#include "sedrock/dem/contact_models.hpp"

namespace sedrock::dem {

int WallSet::add(const Wall& w, std::size_t n_grains) {
  planes.push_back(w);
  shear.emplace_back(n_grains, Vec3::Zero());
  candidates.clear();
  reference_point.clear();  // forces a rebuild with the new wall
  return int(planes.size()) - 1;
}

void WallSet::add_grain() {
  for (auto& ws : shear) ws.push_back(Vec3::Zero());
}

void WallSet::mark_friction_given(std::size_t i) {
  friction_set.resize(planes.size(), false);
  friction_set[i] = true;
}

bool WallSet::moved_too_far(double skin) const {
  if (reference_point.size() != planes.size()) return true;
  const double lim2 = 0.25 * skin * skin;
  for (std::size_t w = 0; w < planes.size(); ++w)
    if ((planes[w].point - reference_point[w]).squaredNorm() > lim2) return true;
  return false;
}

void WallSet::build_candidates(const Particles& p, double skin, bool reset_reference) {
  const std::size_t n = p.size();
  candidates.assign(planes.size(), {});
  const double margin = reset_reference ? skin : 2 * skin;
  if (reset_reference) reference_point.resize(planes.size());
  for (std::size_t w = 0; w < planes.size(); ++w) {
    const Wall& wl = planes[w];
    if (reset_reference) reference_point[w] = wl.point;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = (p.x[i] - wl.point).dot(wl.normal);
      if (s < p.r[i] + margin) candidates[w].push_back(int(i));
      else shear[w][i].setZero();
    }
  }
}

void WallSet::permute_grains(const std::vector<int>& perm) {
  for (auto& ws : shear) {
    std::vector<Vec3> b(ws.size());
    for (std::size_t k = 0; k < perm.size(); ++k) b[k] = ws[std::size_t(perm[k])];
    ws.swap(b);
  }
}

void WallSet::update_areas() {
  for (auto& w : planes) {
    if (w.area_walls[0] < 0) continue;
    double area = w.area_factor;
    for (int q = 0; q < 4; q += 2) {
      const int a = w.area_walls[std::size_t(q)], b = w.area_walls[std::size_t(q) + 1];
      if (a < 0) continue;
      const Wall& wa = planes[std::size_t(a)];
      area *= std::abs((planes[std::size_t(b)].point - wa.point).dot(wa.normal));
    }
    w.area = area;
  }
}

void WallSet::advance(double dt, std::size_t law_index) {
  update_areas();
  for (auto& w : planes) {
    if (w.mode == WallMode::Servo) {
      double gain = w.servo_gain;
      double error = w.servo_target_stress - w.stress();
      if (w.servo_alpha > 0) {  // PFC: G = α A / (K Δt), K = Kn N_c for the linear law
        double k = 0;
        ContactLaws::with(law_index, [&](auto law) {
          using Law = decltype(law);
          k = Law::servo_stiffness(std::get<typename Law::Params>(w.contact), w.contacts, w.stiffness_sum);
        });
        gain = w.servo_alpha * w.area / (k * dt);
        if (w.servo_integral_gain > 0) {
          w.servo_error_sum += error;
          error += w.servo_integral_gain * w.servo_error_sum;
        }
      }
      w.velocity = servo_speed(w.servo_target_stress - error, w.servo_target_stress, gain, w.servo_max_speed) * w.normal;
    }
    if (w.mode != WallMode::Fixed) w.point += w.velocity * dt;
  }
}

}  // namespace sedrock::dem
