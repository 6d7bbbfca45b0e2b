// The interaction layer's registry: the contact laws of unbonded grain-grain and grain-wall
// contacts, selected at run time by name (`contact.model` of a config, LawSettings::model).
//
// A law is one type in its own header under laws/ (laws/linear.hpp is the model to copy). It owns
//   - its constants: `Params` in solver units (with a `friction` member, the one constant System
//     changes during a run), `keys()` (its SI keys of [contact]), `validate()`, `make()` and
//     `make_wall()` (SI -> solver units for grain pairs and for a grain on a wall),
//     `scale_stiffness_N_m()` (K* of the dimensionless units, Eq. 12);
//   - its force: `eval(PairGeometry, shear history, dt, Params)` -> ContactForce, and `needs_mass()`;
//     optionally `eval_batch(ContactBatch&, history, dt, Params)`, the same over a batch of pairs as a
//     vector loop (contact_batch.hpp; the linear law has one), bit for bit what eval() gives;
//   - the stiffness it reports: `critical_dt_s()` with `critical_dt_rule` (the stable step),
//     `tangent_stiffness()` and `servo_stiffness()` (the PFC servo's gain);
//   - its elastic `energy()`, its `name` and its checkpoint `fields()`.
// The pair loop (system_force_pass.hpp) computes the geometry of a batch of touching pairs once
// (batch_pair_geometry) and calls eval_contact_batch() below, a template instantiated for every
// registered law; walls, bonds and cement contacts call eval() pair by pair; nothing else in the
// engine names a law. To add one: write laws/<law>.hpp, include it below and append it to ContactLaws.
//
// Bonds are laws of the same layer with their own constants (bond_law.hpp): a contact bond's
// springs are the linear constants of [material] whatever the contact law, a cement bond has its
// own, and a broken bond's pair goes on under the contact law.
#pragma once
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

#include "sedrock/dem/contact_batch.hpp"
#include "sedrock/dem/errors.hpp"
#include "sedrock/dem/laws/hertz_mindlin.hpp"
#include "sedrock/dem/laws/linear.hpp"

namespace sedrock::dem {

/// A list of law types: their parameter variant and a run-time dispatch by index.
template <class... Laws>
struct LawList {
  using Params = std::variant<typename Laws::Params...>;
  static constexpr std::size_t size = sizeof...(Laws);
  /// Call `f(Law{})` with the law registered at `index` (0: the first).
  template <class F>
  static void with(std::size_t index, F&& f) {
    std::size_t k = 0;
    const bool found = ((k++ == index ? (f(Laws{}), true) : false) || ...);
    if (!found) throw InputError("no contact law number " + std::to_string(index));
  }
  /// The index of the law called `name`; throws InputError listing the registered names.
  static std::size_t index_of(const std::string& name) {
    std::size_t k = 0, found = size;
    ((name == Laws::name ? (found = k, ++k) : ++k), ...);
    if (found == size) {
      std::string all;
      ((all += (all.empty() ? "" : ", ") + std::string("\"") + Laws::name + "\""), ...);
      throw InputError("'contact.model' = \"" + name + "\" is not a contact law; the laws are " + all);
    }
    return found;
  }
};

/// Whether a law has its own vector loop over a ContactBatch (`eval_batch`).
template <class Law, class = void>
struct has_eval_batch : std::false_type {};
template <class Law>
struct has_eval_batch<Law, std::void_t<decltype(Law::eval_batch(std::declval<ContactBatch&>(), std::declval<const Vec3*>(),
                                                                 0.0, std::declval<const typename Law::Params&>()))>>
    : std::true_type {};

/// @brief The law's force on every pair of a batch whose geometry is computed
/// (batch_pair_geometry): its own `eval_batch()` where it has one (optional: a law needs only
/// eval()), else its eval() pair by pair. Each pair's history is read from `shear` (the list's,
/// by slot) and advanced into the batch (ContactBatch::Sx, Sy, Sz).
template <class Law>
void eval_contact_batch(ContactBatch& b, const Vec3* shear, double dt, const typename Law::Params& p) {
  if constexpr (has_eval_batch<Law>::value) {
    Law::eval_batch(b, shear, dt, p);
  } else {
    const int* slot = b.slot();
    for (int c = 0; c < b.count(); ++c) {
      Vec3 s = shear[slot[c]];
      const ContactForce cf = Law::eval(b.geometry(c), s, dt, p);
      b.set_shear(c, s);
      b.set_force(c, cf.force_on_b);
    }
  }
}

/// The registered laws, in checkpoint order (an index is saved with a state: append, never reorder).
using ContactLaws = LawList<LinearLaw, HertzMindlinLaw>;
/// The constants of whichever law a system runs (solver units).
using LawParams = ContactLaws::Params;

/// @brief Call `f(Law{})` with the law called `name` (LawSettings::model).
template <class F>
void with_contact_law(const std::string& name, F&& f) {
  ContactLaws::with(ContactLaws::index_of(name), std::forward<F>(f));
}

/// @brief The stable time step (s) of the law `s.model` for grains of smallest radius `r_min_m`
/// and smallest mass `m_min_kg` (sqrt(m_min/Kn) for the linear law): what an app that picks its own
/// step scales, the same limit System::initialize() enforces.
inline double contact_law_critical_dt_s(const MaterialSI& m, const LawSettings& s, double r_min_m, double m_min_kg) {
  double dt = 0;
  with_contact_law(s.model, [&](auto law) { dt = decltype(law)::critical_dt_s(m, s, r_min_m, m_min_kg); });
  return dt;
}

/// The friction μ of a law's constants.
inline double law_friction(const LawParams& p) {
  return std::visit([](const auto& q) { return q.friction; }, p);
}
inline void set_law_friction(LawParams& p, double mu) {
  std::visit([mu](auto& q) { q.friction = mu; }, p);
}

}  // namespace sedrock::dem
