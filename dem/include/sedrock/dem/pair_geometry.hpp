// What the pair loop computes once for every touching pair (and grain-wall contact) before it asks
// a law for the force: the interaction layer's input (contact_models.hpp).
#pragma once
#include "sedrock/dem/vec.hpp"

namespace sedrock::dem {

/// The geometry and kinematics of one contact between body A and body B, in solver units.
struct PairGeometry {
  Vec3 n;          ///< unit normal from A to B
  double overlap;  ///< Un > 0: the penetration depth
  double r_eff;    ///< effective radius R_A R_B/(R_A + R_B); a grain on a wall: its radius
  Vec3 v_rel;      ///< velocity of B's contact point relative to A's (lever arms included)
  double m_eff;    ///< effective mass m_A m_B/(m_A + m_B) (a wall: the grain's); 0 when the law
                   ///< said it does not need it (Law::needs_mass)
};

}  // namespace sedrock::dem
