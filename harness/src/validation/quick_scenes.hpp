// Quick versions of scene files for the validation sections (dem_scenes, tfm_scenes, cfd_dem_scenes):
// one list entry per scene file with the --set overrides of its quick and (optionally) --full version;
// every check of every scene becomes one record with its tolerance and justification (set in the scene
// kind, harness/src/run/), the scene's run time and, where the scene reports one, its cell-step rate.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ktgf/harness/validation.hpp"

namespace ktgf::harness {

struct QuickScene {
  QuickScene(const char* file_, std::vector<std::string> quick_, std::vector<std::string> full_ = {})
      : file(file_), quick(std::move(quick_)), full(std::move(full_)) {}
  const char* file;                ///< harness/scenes/<file>
  std::vector<std::string> quick;  ///< --set overrides of the quick version
  std::vector<std::string> full;   ///< --set overrides of the --full version (none: the scene file as it is)
};

/// Run every scene of `list` (quick unless opt.full) and collect its checks; a check passes only if the
/// scene also completed.
SectionResult run_quick_scenes(const std::vector<QuickScene>& list, const ValidationOptions& opt);

}  // namespace ktgf::harness
