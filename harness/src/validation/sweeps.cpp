// Section `sweeps`: resolution sweeps (ktgf.sweep/1) of harness/comparisons/sweep_*.json that
// run quickly: the two-fluid 0D cooling against dt (BE order 1, BDF2 order 2, checked), the DEM
// pair restitution against dt/t_c (order 1, checked), the DEM HCS theta(tau) against N (reported:
// model error plus finite-N noise, no order), the 1D manufactured solution against the grid (observed order checked against
// the expected first order), the 2D bubbling bed's bed height and pressure drop against its
// finest grid (order reported; pass = every rung finished with finite values; quick: 5 grids x 1.5 s of bed, ~7 s), and
// the 2D manufactured solution when its sweep file exists. --full merges each file's "full" block
// (the bubbling bed on 10x66, 15x100, 30x200 for 4 s). Reports and work-precision SVGs go to
// <out>/sweep/<file stem>/.
#include <fmt/format.h>

#include <cmath>

#include "ktgf/harness/compare.hpp"
#include "ktgf/harness/validation.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

Section sweeps_section() {
  Section s;
  s.name = "sweeps";
  s.description = "resolution sweeps: MMS (grid, observed order), bubbling bed (grid vs its finest run), work-precision";
  s.run = [](const ValidationOptions& opt) {
    SectionResult r;
    const fs::path dir = fs::path(KTGF_SOURCE_DIR) / "harness" / "comparisons";
    for (const char* f : {"sweep_tfm_hcs_dt.json", "sweep_tfm_mms_grid.json", "sweep_tfm_mms_2d_grid.json",
                          "sweep_dem_restitution_dt.json", "sweep_dem_hcs_n.json", "sweep_tfm_bubbling_bed_grid.json"}) {
      if (!fs::exists(dir / f)) continue;
      const json spec = with_full_block(read_json_file(dir / f), opt.full);
      const json rep = run_sweep(spec, dir, opt.out_dir / "sweep" / fs::path(f).stem());
      for (const auto& m : rep["metrics"]) {
        bool finite = true;
        for (const auto& row : m["rungs"]) finite = finite && row["value"].is_number();
        json rec = {{"name", fmt::format("{}: {}", f, m["name"].get<std::string>())},
                    {"observed_order", m["observed_order"]},
                    {"pairwise_orders", m["pairwise_orders"]},
                    {"error_vs_cost_slope", m["error_vs_cost_slope"]},
                    {"rungs", m["rungs"]},
                    {"plots", rep["plots"]}};
        if (m.contains("expected_order")) {
          rec["expected_order"] = m["expected_order"];
          rec["order_tolerance"] = m["order_tolerance"];
          rec["pass"] = finite && m["pass"].get<bool>();
        } else {
          rec["note"] = "order reported, not checked (converges in distribution); pass = every rung finite";
          rec["pass"] = finite;
        }
        (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
        r.records.push_back(rec);
      }
    }
    return r;
  };
  return s;
}

}  // namespace ktgf::harness
