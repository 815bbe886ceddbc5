#include "quick_scenes.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "ktgf/harness/run.hpp"

namespace ktgf::harness {

SectionResult run_quick_scenes(const std::vector<QuickScene>& list, const ValidationOptions& opt) {
  SectionResult r;
  const std::filesystem::path dir = std::filesystem::path(KTGF_SOURCE_DIR) / "harness" / "scenes";
  for (const auto& q : list) {
    json user = read_json_file(dir / q.file);
    for (const auto& set : opt.full ? q.full : q.quick) apply_set(user, set);
    const RunOutput out = run_scene(resolve_scene(user));
    const json& sum = out.summary;
    for (const auto& c : sum["checks"]) {
      json rec = c;
      rec["name"] = fmt::format("{}: {}", q.file, c["name"].get<std::string>());
      rec["run_time_s"] = sum["run_time_s"];
      if (sum.contains("results") && sum["results"].contains("cell_steps_per_s"))
        rec["cell_steps_per_s"] = sum["results"]["cell_steps_per_s"];
      rec["pass"] = c["pass"].get<bool>() && sum["complete"].get<bool>();
      (rec["pass"].get<bool>() ? r.passed : r.failed) += 1;
      r.records.push_back(rec);
    }
  }
  return r;
}

}  // namespace ktgf::harness
