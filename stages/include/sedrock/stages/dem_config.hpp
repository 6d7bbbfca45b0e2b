// Config sections shared by the DEM apps: [material], [solver] and [sizes] (all SI; see
// docs/config-reference.md for every key and its unit).
#pragma once
#include "sedrock/stages/config.hpp"
#include "sedrock/dem/run_hooks.hpp"
#include "sedrock/dem/size_distribution.hpp"
#include "sedrock/dem/system.hpp"
#include "sedrock/stages/summary.hpp"

namespace sedrock::app {

/// [material]: density_kg_m3, kn_N_m, kt_N_m, friction, cohesion_N, beta_s, gamma_n_per_s, alpha_per_s.
dem::MaterialSI read_material(Config& c, const dem::MaterialSI& defaults);
/// [contact] (or the table `table`, "triaxial.contact" say): `model` (a registered law,
/// contact_models.hpp; default "linear") and the SI keys that law declares (LawKey); a key of
/// another law is an unknown key.
dem::LawSettings read_contact(Config& c, const std::string& table = "contact");
/// `{"model": ..., key: value...}` of the contact law's settings, for summaries.
Json contact_json(const dem::LawSettings& ls);
/// [solver]: dt_s, skin_m, threads, sort_every_builds, allow_large_dt.
void read_solver(Config& c, dem::SystemConfig& sc);
/// [sizes]: law ("uniform", "normal", "lognormal", "table"), r_min_m, r_max_m, mean_m, stddev_m,
/// median_m, sigma_ln, table_radius_m, table_cdf, table_basis ("number" or "mass").
dem::SizeDistribution read_sizes(Config& c, const dem::SizeDistribution& defaults);

Json material_json(const dem::MaterialSI& m);

/// The depositional apps' defaults: Kn = 100 N/m, kt = 66 N/m (softened), γn = 5.784e4 1/s
/// (restitution 0.5 for a mean pair), α = 10 1/s, μ = 0.6, ρ = 2650 kg/m³ (physics-choices.md).
dem::MaterialSI depositional_material_defaults();

/// @brief [material], [contact], [solver] and `gravity_m_s2` of a depositional app, dt = 1e-6 s by default;
/// `threads_override` > 0 and `force` are the command line's --threads and --force.
dem::SystemConfig read_system_config(Config& c, int threads_override, bool force);

/// @brief The hooks of a long DEM stage: a progress line every `progress_every` steps named
/// `stage` with its figure of merit `figure`, and a checkpoint to `checkpoint_path` every
/// `checkpoint_every` steps and every `checkpoint_wall_s` seconds (0: never).
dem::RunHooks stage_hooks(const std::string& stage, const std::string& figure, long progress_every,
                          long checkpoint_every, double checkpoint_wall_s, const std::string& checkpoint_path);

}  // namespace sedrock::app
