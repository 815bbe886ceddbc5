// Section `tfm_scenes`: quick versions of the two-fluid scenes of harness/scenes/tfm_*.json (the
// full versions with --full), every check of every scene a record with its tolerance and
// justification (set in the scene kind, harness/src/run/scene_tfm.cpp) and the scene's cell-step rate.
#include "quick_scenes.hpp"

namespace ktgf::harness {

namespace {

const std::vector<QuickScene>& tfm_scene_list() {
  static const std::vector<QuickScene> s = {
      // the scene files are already quick (< 0.3 s each); --full refines the ladders
      {"tfm_hcs.json", {}, {"dt_ladder=[4e-4, 2e-4, 1e-4, 5e-5, 2.5e-5, 1.25e-5]"}},
      {"tfm_sedimentation.json", {}, {"cells=400", "dt_max=1e-4"}},
      // t_end = 0.5 s would be too early: the bed still compacts (u_s ~ 1e-4 m/s)
      {"tfm_packed_bed.json", {}, {"u_superficial=[0.002, 0.005, 0.01, 0.02, 0.04]"}},
      {"tfm_mms.json", {}, {"cells_ladder=[50, 100, 200, 400, 800]"}},
      {"tfm_mms_2d.json", {}, {"grid_ladder=[8, 16, 32, 64]", "steps_ladder=[20, 40, 80, 160]"}},
      // full 2D system, steady: quick = the file's 16 / 32 / 64 (5 s CPU); --full adds 128 (~ 110 s)
      {"tfm_mms_2d_full.json", {}, {"grid_ladder=[16, 32, 64, 128]"}},
      {"tfm_fluidization.json", {}, {}},
      {"tfm_homogeneous_shear.json", {}, {"alpha_s=[0.01, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.6]"}},
      // granular Couette: quick = alpha_s = 0.3, both wall types (~ 3 s CPU); --full = 0.1, 0.3, 0.5
      {"tfm_couette.json", {"alpha_s=[0.3]"}, {}},
      // 2D bubbling bed: quick = a 12 x 40 bed of half the size for 1.5 s (~ 1.5 s CPU); --full = the 30 x 200, 6 s
      {"tfm_bubbling_bed.json",
       {"nx=12", "ny=40", "width=0.075", "height=0.5", "bed_height=0.25", "t_end=1.5", "t_start_stats=0.5",
        "tol_dp=0.02"},  // same tolerance as the full scene (measured -0.6 +- 0.5 %; before the fixes +8.3 %)
       {}},
  };
  return s;
}

}  // namespace

Section tfm_scenes_section() {
  Section s;
  s.name = "tfm_scenes";
  s.description = "two-fluid column scenes (quick versions): Haff cooling orders, hindered settling, Ergun packed bed, MMS "
                  "orders, simple shear vs Lun";
  s.run = [](const ValidationOptions& opt) {
    return run_quick_scenes(tfm_scene_list(), opt);
  };
  return s;
}

}  // namespace ktgf::harness
