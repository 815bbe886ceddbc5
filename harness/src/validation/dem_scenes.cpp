// Section `dem_scenes`: quick versions of the DEM scenes of harness/scenes/dem_*.json (the full
// versions with --full), every check of every scene a record; the tolerance and its
// justification travel with each record (set in the scene kind, see harness/src/run/).
#include "quick_scenes.hpp"

namespace ktgf::harness {

namespace {

const std::vector<QuickScene>& scene_list() {
  static const std::vector<QuickScene> s = {
      {"dem_binary_collision.json", {"steps_per_contact_sweep=[20, 50, 100]"}},
      {"dem_binary_collision_unequal.json", {}},
      {"dem_binary_collision_hertz.json", {"steps_per_contact_sweep=[50]"}},
      {"dem_wall_drop.json", {}},
      {"dem_wall_drop_2d.json", {}},
      {"dem_sliding_roll.json", {}},
      {"dem_sliding_roll_2d.json", {}},
      {"dem_oblique_impact.json", {}},
      {"dem_settling.json", {"t_end_over_tau_p=15"}},
      {"dem_packing.json", {"n_particles=400", "width_over_d=6"}},
      {"dem_packing_2d.json", {"n_particles=300", "width_over_d=20"}},
      {"dem_hcs.json", {"n_particles=512", "t_end_over_tau=1.0"}},
      {"dem_hcs_hard.json", {"n_particles=1000", "t_end_over_tau=1.0", "soft_k_n=[1e3, 1e4]"}},
      {"dem_hcs_hard_rough.json", {"n_particles=1000", "t_end_over_tau=1.0"}},
      {"dem_hcs_hard_2d.json", {"soft_k_n=[1e6, 1e7]", "tol_soft=0.08"}},
      {"dem_hcs_frictional.json", {"n_particles=512", "t_end_over_tau=1.0"}},
      {"dem_shear.json", {"n_particles=512", "alpha_s_sweep=[0.3]", "strain_equilibration=2", "strain_measure=6"}},
      {"dem_segregation.json", {"n_particles=256", "width_over_d=6", "t_gas=0.5", "control_run=false"}},
  };
  return s;
}

}  // namespace

Section dem_scenes_section() {
  Section s;
  s.name = "dem_scenes";
  s.description = "DEM scenes (quick versions): restitution, apex heights, rolling, Haff cooling, energy books";
  s.run = [](const ValidationOptions& opt) {
    return run_quick_scenes(scene_list(), opt);
  };
  return s;
}

}  // namespace ktgf::harness
