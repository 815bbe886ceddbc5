// Section `cfd_dem_scenes`: quick versions of the CFD-DEM scenes of harness/scenes/cfd_dem_*.json (the full
// versions with --full), every check of every scene a record; the tolerance and its
// justification travel with each record (set in the scene kind, see harness/src/run/).
#include "quick_scenes.hpp"

namespace ktgf::harness {

namespace {

const std::vector<QuickScene>& scene_list() {
  static const std::vector<QuickScene> s = {
      {"cfd_dem_settling.json", {"t_end_over_tau_p=6", "throughput_gas_steps=100"}},
      {"cfd_dem_packed_bed.json",
       {"n_particles=600", "width_over_d=5", "t_settle=0.2", "u_over_umf=[0.3, 0.6, 1.25]", "throughput_gas_steps=10"}},
      {"cfd_dem_binary_bed.json",
       {"n_particles=300", "width_over_d=5", "t_settle=0.2", "throughput_gas_steps=10"}},
  };
  return s;
}

}  // namespace

Section cfd_dem_scenes_section() {
  Section s;
  s.name = "cfd_dem_scenes";
  s.description = "CFD-DEM scenes (quick versions): terminal slip, counter-flow, Ergun dp, bed weight, U_mf, segregation, exchange books";
  s.run = [](const ValidationOptions& opt) {
    return run_quick_scenes(scene_list(), opt);
  };
  return s;
}

}  // namespace ktgf::harness
