// Particle state as a structure of arrays (HOOMD style): one contiguous array per field.
// Values are in the solver's dimensionless units (scales.hpp).
#pragma once
#include <cstdint>
#include <vector>

#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

struct Particles {
  std::vector<std::int64_t> id;  ///< user id (from the pack file), kept through reordering
  std::vector<int> tag;          ///< dense internal id 0..N-1, stable through reordering
  std::vector<Vec3> x;           ///< centre position
  std::vector<Vec3> v;           ///< translational velocity
  std::vector<Vec3> w;           ///< angular velocity
  std::vector<Vec3> f;           ///< resultant force (contacts + body force; drag excluded)
  std::vector<Vec3> t;           ///< resultant torque
  std::vector<double> r;         ///< radius
  std::vector<double> m;         ///< mass
  std::vector<double> inv_m;     ///< 1/mass
  std::vector<double> inv_I;     ///< 1/moment of inertia (2/5 m r² sphere, 1/2 m r² disk)

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    id.resize(n); tag.resize(n); x.resize(n); v.resize(n); w.resize(n); f.resize(n); t.resize(n);
    r.resize(n); m.resize(n); inv_m.resize(n); inv_I.resize(n);
  }
};

}  // namespace sedrock::dem
