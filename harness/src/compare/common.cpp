// Building blocks of compare / sweep / stress: JSON paths, the series table, the run cache.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <ostream>
#include <sstream>

#include "ktgf/harness/compare.hpp"
#include "ktgf/harness/run.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

std::string keys_of(const json& j) {
  std::string s;
  if (!j.is_object()) return s;
  for (auto it = j.begin(); it != j.end(); ++it) s += (s.empty() ? "" : ", ") + it.key();
  return s;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

const json& json_at_path(const json& j, const std::string& path, const std::string& what) {
  if (path.empty()) throw Error(what + ": empty path");
  const json* node = &j;
  std::size_t i = 0;
  std::string walked;
  while (i < path.size()) {
    std::size_t end = path.find_first_of(".[", i);
    if (end == std::string::npos) end = path.size();
    const std::string key = path.substr(i, end - i);
    if (!key.empty()) {
      if (!node->is_object() || !node->contains(key))
        throw Error(fmt::format("{}: '{}' not found (at '{}'{})", what, path, walked.empty() ? key : walked + "." + key,
                                node->is_object() ? "; keys here: " + keys_of(*node) : ", not an object"));
      node = &(*node)[key];
      walked += (walked.empty() ? "" : ".") + key;
    }
    i = end;
    while (i < path.size() && path[i] == '[') {
      const auto close = path.find(']', i);
      if (close == std::string::npos) throw Error(fmt::format("{}: '{}': unclosed '['", what, path));
      const std::string idx = path.substr(i + 1, close - i - 1);
      char* e = nullptr;
      const long k = std::strtol(idx.c_str(), &e, 10);
      if (idx.empty() || *e != '\0') throw Error(fmt::format("{}: '{}': index '{}' is not an integer", what, path, idx));
      if (!node->is_array())
        throw Error(fmt::format("{}: '{}': '{}' is not an array", what, path, walked));
      const long n = long(node->size());
      const long at = k < 0 ? n + k : k;
      if (at < 0 || at >= n)
        throw Error(fmt::format("{}: '{}': index {} out of range (size {})", what, path, k, n));
      node = &(*node)[std::size_t(at)];
      walked += fmt::format("[{}]", k);
      i = close + 1;
    }
    if (i < path.size() && path[i] == '.') ++i;
  }
  return *node;
}

double number_at_path(const json& j, const std::string& path, const std::string& what) {
  const json& v = json_at_path(j, path, what);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();  // a non-finite number stored as null
  if (!v.is_number()) throw Error(fmt::format("{}: '{}' is {}, not a number", what, path, v.type_name()));
  return v.get<double>();
}

std::size_t Table::column(const std::string& name, const std::string& what) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return k;
  std::string list;
  for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c;
  throw Error(fmt::format("{}: no series column '{}' (columns: {})", what, name, list));
}

Table parse_csv(const std::string& text) {
  Table t;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return t;
  {
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) t.columns.push_back(cell);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> r;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) r.push_back(std::strtod(cell.c_str(), nullptr));
    t.rows.push_back(std::move(r));
  }
  return t;
}

json with_full_block(json spec, bool full) {
  if (full && spec.contains("full")) {
    if (!spec["full"].is_object()) throw Error("\"full\" must be an object of replacement keys, got " + spec["full"].dump());
    for (auto it = spec["full"].begin(); it != spec["full"].end(); ++it) spec[it.key()] = it.value();
  }
  spec.erase("full");
  return spec;
}

std::string scene_hash(const json& scene) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : scene.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

CachedRun run_cached(const json& scene, const fs::path& cache_dir, std::ostream* log, const std::atomic<bool>* stop) {
  CachedRun r;
  r.hash = scene_hash(scene);
  const fs::path dir = cache_dir.empty() ? fs::path() : cache_dir / r.hash;
  if (!dir.empty() && fs::exists(dir / "summary.json") && fs::exists(dir / "series.csv")) {
    try {
      json s = read_json_file(dir / "summary.json");
      if (s.value("complete", false) && s.contains("config") && s["config"] == scene) {
        r.summary = std::move(s);
        r.series = parse_csv(read_text(dir / "series.csv"));
        r.cached = true;
        if (log) *log << fmt::format("  cached {} ({})\n", r.hash, scene.value("scene", "?"));
        return r;
      }
    } catch (const std::exception&) {
      // unreadable cache entry: run again and overwrite it
    }
  }
  if (log) *log << fmt::format("  run    {} ({}) ...", r.hash, scene.value("scene", "?")) << std::flush;
  RunOutput out = run_scene(scene, stop, false);
  if (log) *log << fmt::format(" {:.2f} s\n", out.summary.value("run_time_s", 0.0));
  if (!dir.empty()) {
    write_atomic(dir / "scene.json", scene.dump(2) + "\n");
    write_atomic(dir / "series.csv", out.series_csv);
    write_atomic(dir / "summary.json", out.summary.dump(2) + "\n");
  }
  r.summary = std::move(out.summary);
  r.series = parse_csv(out.series_csv);
  return r;
}

void apply_overrides(json& user, const json& set, const std::string& what) {
  if (set.is_null()) return;
  if (set.is_object()) {
    for (auto it = set.begin(); it != set.end(); ++it) apply_set(user, it.key() + "=" + it.value().dump());
    return;
  }
  if (set.is_array()) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      if (!set[i].is_string()) throw Error(fmt::format("{}[{}]: expected a \"path=value\" string", what, i));
      apply_set(user, set[i].get<std::string>());
    }
    return;
  }
  throw Error(fmt::format("{}: expected an object {{\"path\": value}} or an array of \"path=value\" strings", what));
}

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0) || !std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, n += 1;
  }
  const double den = n * sxx - sx * sx;
  if (n < 2 || !(std::abs(den) > 0)) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / den;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return nan;
  const double slack = 1e-9 * std::max(std::abs(x.back() - x.front()), std::abs(x.back()));
  if (xq < x.front() && xq >= x.front() - slack) xq = x.front();  // round-off at the ends
  if (xq > x.back() && xq <= x.back() + slack) xq = x.back();
  if (!(xq >= x.front() && xq <= x.back())) return nan;
  std::size_t lo = 0, hi = x.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (x[mid] <= xq ? lo : hi) = mid;
  }
  if (x[hi] == x[lo]) return y[lo];
  const double t = (xq - x[lo]) / (x[hi] - x[lo]);
  return y[lo] + t * (y[hi] - y[lo]);
}

}  // namespace ktgf::harness
