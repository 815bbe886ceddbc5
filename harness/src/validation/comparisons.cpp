// Sections `comparisons` and `scene_stress`:
//   comparisons   harness/comparisons/hcs_tfm_vs_dem.json (quick: 256 spheres, 3 seeds) - the
//                 two-fluid closure sets against DEM on the homogeneous cooling, one record per
//                 (metric, run) with error, noise and pass, plus the closure selection; and
//                 harness/comparisons/shear_tfm_vs_dem.json (homogeneous shear, Lun alpha = 1
//                 and 1.6 against DEM Lees-Edwards), one record per (metric, run).
//   scene_stress  quick stress maps of the DEM (dem_hcs: dt/t_c x alpha_s) and the two-fluid
//                 column (tfm_sedimentation: dilute limit to dense x CFL; stiff drag dt/tau_p 0.1 to
//                 1e4; tfm_hcs: theta toward zero, dense, stiff cooling), one record per
//                 point: pass = the point ended finite and bounded, or was refused with a message.
// Reports (report.json / stress.json and the SVGs) go to <out>/compare/... and <out>/stress/...
#include <fmt/format.h>

#include <algorithm>

#include "ktgf/harness/compare.hpp"
#include "ktgf/harness/validation.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

// harness/comparisons/shear_tfm_vs_dem.json (quick: the file's 512 spheres x 2 seeds, 3 + 12
// strains; --full: 1000 spheres, 4 seeds, 5 + 20 strains). Expected outcome, stated before the run
// is scored: every two-fluid metric within its tolerance of the DEM except those listed in
// `expected_fail` (measured, see the README table); the DEM flatness within 10 % of the Maxwellian.
void shear_comparison_records(const ValidationOptions& opt, SectionResult& r) {
  const fs::path file = fs::path(KTGF_SOURCE_DIR) / "harness" / "comparisons" / "shear_tfm_vs_dem.json";
  json cmp = load_comparison(file);
  if (opt.full)
    for (auto& run : cmp["runs"])
      if (run.contains("scene") && run["scene"] == "dem_shear.json") {
        run["set"]["n_particles"] = 1000;
        run["set"]["strain_equilibration"] = 5;
        run["set"]["strain_measure"] = 20;
        run["replicas"] = 4;
      }
  const json rep = run_comparison(cmp, file.parent_path(), opt.out_dir / "compare" / "shear_tfm_vs_dem");
  // measured (quick, 2 x 512 spheres): DEM theta* = 1.82 +- 0.07, p* = 0.861, tau* = 0.242, tau/p = 0.282;
  // Lun alpha = 1 within 3-8 %, alpha = 1.6 (MFiX) 28-36 % high in theta, p, tau (ratio within 6 %)
  static const std::vector<std::string> expected_fail = {"tfm_lun_a1.6/theta_star", "tfm_lun_a1.6/u_rms_star",
                                                         "tfm_lun_a1.6/p_star", "tfm_lun_a1.6/tau_star"};
  for (const auto& m : rep["metrics"])
    for (const auto& v : m["runs"]) {
      if (!v["available"].get<bool>() || v["run"] == rep["reference"]) continue;
      const std::string key = v["run"].get<std::string>() + "/" + m["name"].get<std::string>();
      const bool expect_pass = std::find(expected_fail.begin(), expected_fail.end(), key) == expected_fail.end();
      json rec = {{"name", fmt::format("shear_tfm_vs_dem: {} {} ({} level)", v["run"].get<std::string>(),
                                       m["name"].get<std::string>(), m["level"].get<std::string>())},
                  {"value", v["value"]}, {"uncertainty", v["uncertainty"]}, {"error", v["error"]},
                  {"tolerance", m["tolerance"]}, {"exceeds_noise", v["exceeds_noise"]},
                  {"expected_pass", expect_pass}, {"metric_pass", v["pass"]},
                  {"pass", v["pass"].get<bool>() == expect_pass}};
      (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
      r.records.push_back(rec);
    }
  for (const auto& m : rep["metrics"])  // the DEM reference values themselves, for the report
    for (const auto& v : m["runs"])
      if (v["run"] == rep["reference"]) {
        const bool ok = v["value"].is_number();
        r.records.push_back({{"name", fmt::format("shear_tfm_vs_dem: dem {} (reference value)", m["name"].get<std::string>())},
                             {"value", v["value"]}, {"uncertainty", v["uncertainty"]}, {"pass", ok}});
        (ok ? r.passed : r.failed) += 1;
      }
}

}  // namespace

Section comparisons_section() {
  Section s;
  s.name = "comparisons";
  s.description = "TFM closure sets vs DEM on the homogeneous cooling (mean + fluctuation level, noise, selection)";
  s.run = [](const ValidationOptions& opt) {
    SectionResult r;
    const fs::path file = fs::path(KTGF_SOURCE_DIR) / "harness" / "comparisons" / "hcs_tfm_vs_dem.json";
    json cmp = load_comparison(file);
    if (!opt.full)
      for (auto& run : cmp["runs"])
        if (run["scene"] == "dem_hcs.json") {
          run["set"]["n_particles"] = 256;
          if (run.contains("replicas")) run["replicas"] = 3;
        }
    const json rep = run_comparison(cmp, file.parent_path(), opt.out_dir / "compare" / "hcs_tfm_vs_dem");
    // Expected outcome, stated before the run: Carnahan-Starling closure sets agree with DEM
    // within the tolerance; the Lun g0 (1.7x the CS value at alpha_s = 0.1) cools much faster.
    for (const auto& m : rep["metrics"])
      for (const auto& v : m["runs"]) {
        if (!v["available"].get<bool>() || v["run"] == rep["reference"]) continue;
        const std::string run = v["run"].get<std::string>();
        const bool expect_pass = run.find("lun") == std::string::npos;
        json rec = {{"name", fmt::format("hcs_tfm_vs_dem: {} {} ({} level)", run, m["name"].get<std::string>(),
                                         m["level"].get<std::string>())},
                    {"error", v["error"]}, {"tolerance", m["tolerance"]}, {"exceeds_noise", v["exceeds_noise"]},
                    {"expected_pass", expect_pass}, {"metric_pass", v["pass"]},
                    {"pass", v["pass"].get<bool>() == expect_pass}};
        (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
        r.records.push_back(rec);
      }
    const auto& sel = rep["selection"];
    json rec = {{"name", "hcs_tfm_vs_dem: closure selection picks a Carnahan-Starling set"},
                {"cheapest_passing", sel["cheapest_passing"]}, {"candidates", sel["candidates"]}};
    rec["pass"] = sel["cheapest_passing"].is_string() &&
                  sel["cheapest_passing"].get<std::string>().find("tfm_cs") == 0;
    (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
    r.records.push_back(rec);
    shear_comparison_records(opt, r);
    return r;
  };
  return s;
}

Section scene_stress_section() {
  Section s;
  s.name = "scene_stress";
  s.description = "stress maps of the DEM and two-fluid scenes: every point finite and bounded, or refused by name";
  s.run = [](const ValidationOptions& opt) {
    SectionResult r;
    const fs::path dir = fs::path(KTGF_SOURCE_DIR) / "harness" / "comparisons";
    for (const char* f : {"stress_dem_hcs.json", "stress_tfm_sedimentation.json", "stress_tfm_stiff_drag.json",
                          "stress_tfm_theta.json"}) {
      const json spec = with_full_block(read_json_file(dir / f), opt.full);
      const json rep = run_stress(spec, dir, opt.out_dir / "stress" / fs::path(f).stem());
      for (const auto& p : rep["points"]) {
        const std::string st = p["status"].get<std::string>();
        // a refusal with a message, or a finished run that stayed finite and bounded, passes;
        // a crash of the solver, a NaN, a run out of time or out of bounds fails.
        const bool ok = st == "rejected" || ((st == "pass" || st == "checks_failed") && p.value("bounded", false) &&
                                             p.value("conservative", false));
        json rec = p;
        rec["name"] = fmt::format("{}: {}", f, p["point"].dump());
        rec["pass"] = ok;
        (ok ? r.passed : r.failed) += 1;
        r.records.push_back(rec);
      }
    }
    return r;
  };
  return s;
}

}  // namespace ktgf::harness
