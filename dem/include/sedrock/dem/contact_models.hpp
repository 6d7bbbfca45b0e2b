// The registry of contact laws for grain-grain and grain-wall contacts. The pair loop in
// system.cpp is written once as a template over a model; each model is a small stateless evaluator
// in its own header (contact_law.hpp for the linear law). To add a law (Hertz-Mindlin, say): write
// its evaluator beside linear_contact(), give it a model struct with the same eval() signature, and
// add one enum value and one case below. Nothing else changes.
//
// Bonds are not a contact model: a bonded pair is evaluated by contact_bond() (bond_law.hpp) with
// the same contact parameters, whatever the model; a broken bond falls back to the model.
#pragma once
#include <string>

#include "sedrock/dem/contact_law.hpp"

namespace sedrock::dem {

enum class ContactModel : int {
  Linear = 0,  ///< linear spring-dashpot-slider, Eq. 6-9 (contact_law.hpp)
};

/// The linear law as a model: overlap, effective radius (unused here), relative velocity,
/// history, effective mass, time step, parameters -> force on B.
struct LinearContactModel {
  static constexpr const char* name = "linear";
  SEDROCK_ALWAYS_INLINE static ContactForce eval(const Vec3& n, double overlap, double /*r_eff*/,
                                                 const Vec3& v_rel, Vec3& shear, double m_eff, double dt,
                                                 const ContactParams& p) {
    return linear_contact(n, overlap, v_rel, shear, m_eff, dt, p);
  }
};

/// @brief Call `f(Model{})` with the evaluator type registered for `m`.
template <class F>
void with_contact_model(ContactModel m, F&& f) {
  switch (m) {
    case ContactModel::Linear:
      f(LinearContactModel{});
      return;
  }
  f(LinearContactModel{});
}

/// Name of a model ("linear"), for summaries.
inline std::string contact_model_name(ContactModel m) {
  std::string s = "unknown";
  with_contact_model(m, [&](auto model) { s = decltype(model)::name; });
  return s;
}

}  // namespace sedrock::dem
