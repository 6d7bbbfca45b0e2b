// The grains' material in SI units, and the settings of the contact law chosen for it
// (`[material]` and `[contact]` of a config; docs/config-reference.md).
#pragma once
#include <map>
#include <string>

namespace sedrock::dem {

/// Material and the linear law's contact constants in SI units. The linear law (Eq. 6-9) and the
/// contact bonds read kn, kt, β and γn from here; every law reads the density, μ and the drag.
struct MaterialSI {
  double density_kg_m3 = 2650;
  double kn_N_m = 8.0e10;        ///< normal contact stiffness Kn
  double kt_N_m = 5.3e10;        ///< tangential stiffness kt
  double friction = 0.6;         ///< μ
  double cohesion_N = 0;         ///< c of Eq. 8
  double beta_s = 0;             ///< stiffness-proportional damping β (s)
  double gamma_n_per_s = 0;      ///< normal dashpot γn (1/s): F = -m_eff γn v_n
  double alpha_per_s = 0;        ///< velocity-proportional (fluid) damping α (1/s), Eq. 3
  /// The drag α also acts on the spin, -α I ω (true: the paper's Eq. 3 read for both); false
  /// leaves the spin undamped by it, as a LAMMPS job can express it (`fix addforce` has no torque).
  bool spin_drag = true;
  /// PFC's local damping coefficient c in [0, 1): each component of the resultant force and
  /// moment on a grain is reduced by c·|F|·sign(v) (no dashpots, no drag on absolute velocity).
  double local_damping = 0;
};

/// The law of unbonded grain-grain and grain-wall contacts: its registered name
/// (contact_models.hpp) and its own SI constants by key, as `[contact]` of a config holds them
/// (`contact.model` and, for instance, `contact.youngs_modulus_Pa`). Each law declares its keys
/// (LawKey) and validates them; the linear law has none of its own (it reads [material]).
struct LawSettings {
  std::string model = "linear";
  std::map<std::string, double> values;
  /// The value of `key`, or `fallback` when the settings do not set it.
  double value(const std::string& key, double fallback) const {
    const auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
};

/// One SI constant a law reads from `[contact]`: its key (with the unit in its name), the default
/// and what it means; docs and the config reader list them from here.
struct LawKey {
  const char* key;
  double default_value;
  const char* meaning;
};

}  // namespace sedrock::dem
