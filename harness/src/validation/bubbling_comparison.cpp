// Section `bubbling_tfm_vs_cfd_dem`: harness/comparisons/bubbling_tfm_vs_cfd_dem.json, the two-fluid
// model against two-way coupled CFD-DEM on the same pseudo-2D bubbling bed (issue 6 scene 3,
// issue 7). Quick version: a narrower, shallower bed of 1500 spheres (the TFM run gets the same
// box, grid and solids inventory), 2 s; --full the comparison file as written (1e4 spheres, 3 s).
// Records: every check of the CFD-DEM scene (dp vs weight, exchange books, gas volume balance,
// expansion), then one record per (metric, TFM run): value, reference, error, noise, pass. A
// metric outside its tolerance fails its record: the disagreement is reported, not hidden.
#include <fmt/format.h>

#include "ktgf/harness/compare.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/harness/validation.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

/// The quick bed: width 0.02 m (8 cells), height 0.1 m (40 cells), 1500 spheres (H_mf ~ 0.023 m),
/// softer contacts (k_n = 50 N/m, 10 steps per contact), 2 s with statistics after 0.7 s (both runs):
/// the CFD-DEM bed starts from a loose lattice (46 mm tall) whose collapse throws one large slug
/// (bed top 84 mm at 0.3 s) that decays over ~0.6 s; statistics from 0.3 s (the former window, 0.7 s
/// long) counted it, and its 1.4 Hz periodogram bins made one bin 33 % of the bubbling frequency.
void make_quick(json& cmp) {
  const double n = 1500, vp = 3.141592653589793 / 6 * 1e-9, W = 0.02, depth = 3e-3, a = 0.55;
  const double h0 = n * vp / (W * depth * a);
  for (auto& run : cmp["runs"]) {
    json& s = run["set"];
    s["nx"] = 8;
    s["ny"] = 40;
    s["width"] = W;
    s["height"] = 0.1;
    s["t_end"] = 2.0;
    s["t_start_stats"] = 0.7;
    s["probe_heights"] = {0.005, 0.01, 0.015, 0.02};
    if (run["scene"] == "cfd_dem_bubbling_bed.json") {
      s["n_particles"] = n;
      s["contact.k_n"] = 50.0;
      s["contact.steps_per_contact"] = 10;
      s["throughput_gas_steps"] = 10;
    } else {
      s["bed_height"] = h0;
    }
  }
  // rows at 0.25, 0.5 and 0.9 H0 of the quick bed (dy = 2.5 mm)
  const auto row = [&](double f) { return int(f * h0 / 2.5e-3); };
  for (auto& m : cmp["metrics"]) {
    const std::string name = m["name"].get<std::string>();
    int j = -1;
    if (name == "alpha_s_mean_at_quarter_bed") j = row(0.25);
    if (name == "alpha_s_mean_at_half_bed") j = row(0.5);
    if (name == "alpha_s_mean_at_bed_top") j = row(0.9);
    if (j >= 0) m["path"] = fmt::format("results.profile_vs_height[{}].alpha_s_mean", j);
  }
}

}  // namespace

Section bubbling_comparison_section() {
  Section s;
  s.name = "bubbling_tfm_vs_cfd_dem";
  s.description = "TFM vs two-way coupled CFD-DEM on the pseudo-2D bubbling bed (mean + fluctuation level)";
  s.run = [](const ValidationOptions& opt) {
    SectionResult r;
    const fs::path file = fs::path(KTGF_SOURCE_DIR) / "harness" / "comparisons" / "bubbling_tfm_vs_cfd_dem.json";
    json cmp = load_comparison(file);
    if (!opt.full) make_quick(cmp);
    const fs::path out = opt.out_dir / "compare" / "bubbling_tfm_vs_cfd_dem";
    // the CFD-DEM scene's own checks (the comparison then finds the run in its cache)
    for (const auto& run : cmp["runs"]) {
      if (run["scene"] != "cfd_dem_bubbling_bed.json") continue;
      json user = read_json_file(fs::path(KTGF_SOURCE_DIR) / "harness" / "scenes" / "cfd_dem_bubbling_bed.json");
      apply_overrides(user, run["set"], "runs[0].set");
      const CachedRun c = run_cached(resolve_scene(user), out / "runs");
      for (const auto& ch : c.summary["checks"]) {
        json rec = ch;
        rec["name"] = fmt::format("cfd_dem_bubbling_bed: {}", ch["name"].get<std::string>());
        rec["run_time_s"] = c.summary["run_time_s"];
        rec["pass"] = ch["pass"].get<bool>() && c.summary["complete"].get<bool>();
        (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
        r.records.push_back(rec);
      }
      const json& res = c.summary["results"];
      json rec = {{"name", "cfd_dem_bubbling_bed: throughput (particle-steps/s, coupling on / off) and coupling share"},
                  {"throughput", res.value("throughput", json::object())},
                  {"coupling_time_share_main_run", res.value("coupling_time_share_main_run", 0.0)},
                  {"pass", true}};
      r.passed += 1;
      r.records.push_back(rec);
    }
    const json rep = run_comparison(cmp, file.parent_path(), out);
    for (const auto& m : rep["metrics"])
      for (const auto& v : m["runs"]) {
        if (!v["available"].get<bool>() || v["run"] == rep["reference"]) continue;
        json rec = {{"name", fmt::format("bubbling_tfm_vs_cfd_dem: {} {} ({} level)", v["run"].get<std::string>(),
                                         m["name"].get<std::string>(), m["level"].get<std::string>())},
                    {"tolerance", m["tolerance"]}, {"pass", v["pass"]}};
        for (const char* k : {"value", "difference", "error", "uncertainty", "noise", "z", "exceeds_noise"})
          if (v.contains(k)) rec[k] = v[k];
        (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
        r.records.push_back(rec);
      }
    return r;
  };
  return s;
}

}  // namespace ktgf::harness
