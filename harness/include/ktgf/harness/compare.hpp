// Comparisons of runs (mean and fluctuation level, statistical noise, closure selection), resolution
// sweeps (cost against error, observed order) and scene stress maps. Schemas: ktgf.compare/1,
// ktgf.sweep/1, ktgf.stress/1 (README, section "Comparisons, sweeps and stress maps").
//
//   ktgf compare COMPARISON.json --out DIR
//   ktgf sweep   SCENE.json --param KEY --values [..] --metric PATH [--reference finest|PATH] --out DIR
//   ktgf sweep   SWEEP.json --out DIR
//   ktgf stress  SCENE.json --grid KEY=[..] [--grid ...] [--set k=v] [--max-seconds S] --out DIR
//   ktgf stress  STRESS.json --out DIR
//
// Every run goes through a cache in DIR/runs/<hash of the resolved scene>/ (scene.json,
// summary.json, series.csv), so a second call only runs what is missing. Every output is
// written atomically (io.hpp). Bad input raises Error naming the JSON path.
#pragma once
#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "ktgf/harness/io.hpp"
#include "ktgf/harness/validation.hpp"

namespace ktgf::harness {

// ---- building blocks (exposed for tests) ---------------------------------------------------------

/// Value at a dotted path with optional indices ("results.bdf2.runs[-1].theta_end"; negative
/// indices count from the end). Error naming `what` and the missing step when absent.
const json& json_at_path(const json& j, const std::string& path, const std::string& what);
/// Number at a path (Error when absent or not a number).
double number_at_path(const json& j, const std::string& path, const std::string& what);

/// series.csv as columns of doubles.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Index of a column; Error naming `what` and the known columns when absent.
  [[nodiscard]] std::size_t column(const std::string& name, const std::string& what) const;
};
Table parse_csv(const std::string& text);

/// FNV-1a 64-bit of the compact JSON text of a resolved scene, as 16 hex digits.
std::string scene_hash(const json& resolved_scene);

/// One run of a resolved scene through the cache folder `cache_dir` (empty: no cache).
struct CachedRun {
  json summary;
  Table series;
  std::string hash;
  bool cached = false;
};
CachedRun run_cached(const json& resolved_scene, const std::filesystem::path& cache_dir, std::ostream* log = nullptr,
                     const std::atomic<bool>* stop = nullptr);

/// Apply overrides to a user scene: an object {"a.b": value} or an array of "a.b=value" strings.
void apply_overrides(json& user, const json& set, const std::string& what);

/// Least-squares slope of log(y) against log(x) over the points with x, y > 0 (NaN if < 2 points).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

/// Linear interpolation of (x, y) at xq (x increasing); NaN outside [x.front(), x.back()].
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq);

// ---- the three tools -------------------------------------------------------------------------

/// Load a comparison file (relative scene paths resolve against its folder).
json load_comparison(const std::filesystem::path& file);
/// Run a comparison (as loaded; `base_dir` resolves relative paths), write DIR/report.json and
/// the SVGs, return the report (schema ktgf.compare/1).
json run_comparison(const json& comparison, const std::filesystem::path& base_dir, const std::filesystem::path& out_dir,
                    std::ostream* log = nullptr);
json run_comparison_file(const std::filesystem::path& file, const std::filesystem::path& out_dir,
                         std::ostream* log = nullptr);

/// A sweep or stress spec with its "full" block (the long version: keys that replace the quick ones) merged in
/// when `full`, and the block removed either way.
json with_full_block(json spec, bool full);

/// A sweep spec (schema of README): scene, set, param, values, metrics, ... -> DIR/sweep.json.
json run_sweep(const json& spec, const std::filesystem::path& base_dir, const std::filesystem::path& out_dir,
               std::ostream* log = nullptr);
/// A stress spec: scene, set, grid {key: [values]}, max_seconds -> DIR/stress.json + stress_map.svg.
json run_stress(const json& spec, const std::filesystem::path& base_dir, const std::filesystem::path& out_dir,
                std::ostream* log = nullptr);

int cmd_compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_sweep(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_stress(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Validation sections: the quick TFM-vs-DEM cooling comparison and the quick stress maps.
Section comparisons_section();
Section scene_stress_section();
/// Validation section: the quick resolution sweeps (MMS grid orders, bubbling bed vs its finest grid).
Section sweeps_section();

}  // namespace ktgf::harness
