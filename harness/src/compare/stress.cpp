// `ktgf stress`: a scene over a grid of demanding parameters. Each point is run on its own, under
// a time limit, with every exception caught, and recorded: finite (no NaN/inf in the results and
// the series), bounded (solids fraction in [0, alpha_max], theta >= 0 where reported),
// conservative (mass and momentum checks, solids mass drift; the energy books are accuracy), complete, how far it got.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <map>
#include <mutex>
#include <ostream>
#include <thread>

#include "ktgf/harness/compare.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/harness/svg.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

bool all_finite(const json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j)
      if (!all_finite(v)) return false;
  return true;
}

bool contains_any(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (s.find(w) != std::string::npos) return true;
  return false;
}

/// Runs `f` with a stop flag raised after `seconds`.
template <class F>
auto with_deadline(double seconds, F&& f) {
  std::atomic<bool> stop{false};
  std::mutex mx;
  std::condition_variable cv;
  bool done = false;
  std::thread timer([&] {
    std::unique_lock lk(mx);
    if (!cv.wait_for(lk, std::chrono::duration<double>(seconds), [&] { return done; })) stop.store(true);
  });
  auto finish = [&] {
    {
      std::lock_guard lk(mx);
      done = true;
    }
    cv.notify_all();
    timer.join();
  };
  try {
    auto r = f(&stop);
    finish();
    return r;
  } catch (...) {
    finish();
    throw;
  }
}

struct GridAxis {
  std::string key;
  json values;
};

}  // namespace

json run_stress(const json& spec, const fs::path& base, const fs::path& out_dir, std::ostream* log) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!spec.is_object()) throw Error("stress: expected a JSON object");
  require_keys(spec, {"schema", "name", "description", "scene", "set", "grid", "max_seconds", "time_column",
                      "t_end_path", "mass_tolerance", "record", "note", "full"},
               "");
  if (!spec.contains("scene") || !spec["scene"].is_string()) throw Error("scene: expected a scene file name");
  fs::path scene_file;
  for (const fs::path& p : {fs::path(spec["scene"].get<std::string>()), base / spec["scene"].get<std::string>(),
                            fs::path(KTGF_SOURCE_DIR) / "harness" / "scenes" / spec["scene"].get<std::string>()})
    if (scene_file.empty() && fs::exists(p)) scene_file = p;
  if (scene_file.empty()) throw Error(fmt::format("scene: file '{}' not found", spec["scene"].get<std::string>()));
  std::vector<GridAxis> axes;
  if (!spec.contains("grid")) throw Error("grid: missing ({\"key\": [values], ...} or [{\"key\", \"values\"}])");
  const json& g = spec["grid"];
  if (g.is_object()) {
    for (auto it = g.begin(); it != g.end(); ++it) axes.push_back({it.key(), it.value()});
  } else if (g.is_array()) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (!g[i].is_object() || !g[i].contains("key") || !g[i]["key"].is_string() || !g[i].contains("values"))
        throw Error(fmt::format("grid[{}]: expected {{\"key\": path, \"values\": [..]}}", i));
      axes.push_back({g[i]["key"].get<std::string>(), g[i]["values"]});
    }
  } else {
    throw Error("grid: expected an object or an array");
  }
  if (axes.empty()) throw Error("grid: no axis");
  std::size_t total = 1;
  for (const auto& a : axes) {
    if (!a.values.is_array() || a.values.empty()) throw Error(fmt::format("grid.{}: expected a non-empty array", a.key));
    total *= a.values.size();
  }
  if (total > 10000) throw Error(fmt::format("grid: {} points (at most 10000)", total));
  const double max_s = spec.contains("max_seconds") ? spec["max_seconds"].get<double>() : 60.0;
  if (!(max_s > 0)) throw Error("max_seconds: must be > 0");
  const std::string tcol = spec.value("time_column", "t");
  const std::string tend_path = spec.value("t_end_path", "");
  const double mass_tol = spec.contains("mass_tolerance") ? spec["mass_tolerance"].get<double>() : 1e-10;
  // summary paths copied into every point's record (e.g. "results.dt_over_tau_p": what a point reached)
  std::vector<std::string> record_paths;
  if (spec.contains("record")) {
    if (!spec["record"].is_array()) throw Error("record: expected an array of summary paths");
    for (std::size_t i = 0; i < spec["record"].size(); ++i) {
      if (!spec["record"][i].is_string()) throw Error(fmt::format("record[{}]: expected a summary path string", i));
      record_paths.push_back(spec["record"][i].get<std::string>());
    }
  }

  json points = json::array();
  std::map<std::string, std::size_t> counts;
  std::vector<std::size_t> idx(axes.size(), 0);
  for (std::size_t p = 0; p < total; ++p) {
    std::size_t rem = p;
    json at = json::object();
    for (std::size_t a = axes.size(); a-- > 0;) {
      idx[a] = rem % axes[a].values.size();
      rem /= axes[a].values.size();
    }
    for (std::size_t a = 0; a < axes.size(); ++a) at[axes[a].key] = axes[a].values[idx[a]];
    json rec = {{"point", at}, {"index", idx}};
    const auto ts = std::chrono::steady_clock::now();
    try {
      json user = read_json_file(scene_file);
      if (spec.contains("set")) apply_overrides(user, spec["set"], "set");
      for (std::size_t a = 0; a < axes.size(); ++a) apply_set(user, axes[a].key + "=" + axes[a].values[idx[a]].dump());
      const json scene = resolve_scene(user);
      const RunOutput out = with_deadline(max_s, [&](const std::atomic<bool>* stop) { return run_scene(scene, stop, false); });
      const json& s = out.summary;
      const Table series = parse_csv(out.series_csv);
      bool finite = all_finite(s["results"]);
      for (const auto& row : series.rows)
        for (double v : row) finite = finite && std::isfinite(v);
      for (const auto& c : s["checks"]) finite = finite && c.contains("measured") && !c["measured"].is_null() && all_finite(c);
      const json& res = s["results"];
      const json& cfg = s["config"];
      bool bounded = finite;
      if (res.contains("min_alpha_s") && res["min_alpha_s"].is_number()) bounded = bounded && res["min_alpha_s"].get<double>() >= -1e-12;
      if (res.contains("max_alpha_s") && res["max_alpha_s"].is_number() && cfg.contains("alpha_max"))
        bounded = bounded && res["max_alpha_s"].get<double>() <= cfg["alpha_max"].get<double>() + 1e-12;
      for (const char* k : {"theta_end", "min_theta"})
        if (res.contains(k) && res[k].is_number()) bounded = bounded && res[k].get<double>() >= 0;
      bool conservative = finite;
      double drift = nan;
      json failed = json::array();
      std::size_t passed_checks = 0;
      for (const auto& c : s["checks"]) {
        const bool ok = c.value("pass", false);
        const std::string nm = c.value("name", "");
        if (ok) ++passed_checks;
        else if (failed.size() < 6) failed.push_back(nm);
        if (!ok && contains_any(nm, {"mass", "momentum"})) conservative = false;
        if (!ok && contains_any(nm, {"min alpha", "negative", "bounded"})) bounded = false;
      }
      for (const char* k : {"solids_mass_drift", "mass_drift"})
        if (res.contains(k) && res[k].is_number()) drift = res[k].get<double>();
      if (std::isfinite(drift) && std::abs(drift) > mass_tol) conservative = false;
      const bool complete = s.value("complete", false);
      double reached = complete ? 1.0 : nan;
      if (!complete && !series.rows.empty()) {
        double t_end = nan;
        if (!tend_path.empty()) t_end = number_at_path(s, tend_path, "t_end_path");
        else if (cfg.contains("t_end") && cfg["t_end"].is_number()) t_end = cfg["t_end"].get<double>();
        else if (res.contains("t_end") && res["t_end"].is_number()) t_end = res["t_end"].get<double>();
        for (std::size_t k = 0; k < series.columns.size(); ++k)
          if (series.columns[k] == tcol && std::isfinite(t_end) && t_end > 0) reached = series.rows.back()[k] / t_end;
      }
      std::string status = !finite ? "non_finite" : !complete ? "incomplete"
                         : (!bounded || !conservative || failed.size() > 0) ? "checks_failed" : "pass";
      rec.update({{"status", status}, {"finite", finite}, {"bounded", bounded}, {"conservative", conservative},
                  {"complete", complete}, {"reached", num(reached)}, {"checks_passed", passed_checks},
                  {"checks_failed", s["checks"].size() - passed_checks}, {"failed_checks", failed},
                  {"mass_drift", num(drift)}, {"run_time_s", s.value("run_time_s", 0.0)}});
      if (!record_paths.empty()) {
        json recorded = json::object();
        for (const auto& path : record_paths) {
          try {
            recorded[path] = num(number_at_path(s, path, "record"));
          } catch (const Error&) {
            recorded[path] = nullptr;  // absent in this point's summary (e.g. refused before the run)
          }
        }
        rec["recorded"] = recorded;
      }
    } catch (const registry::NonFiniteResult& e) {
      rec.update({{"status", "non_finite"}, {"message", e.what()}, {"finite", false}, {"reached", 0.0}});
    } catch (const Error& e) {
      // a documented refusal of the input (the scene or a closure names the key and value)
      rec.update({{"status", "rejected"}, {"message", e.what()}, {"finite", nullptr}, {"reached", 0.0}});
    } catch (const std::exception& e) {
      rec.update({{"status", "error"}, {"message", e.what()}, {"finite", nullptr}, {"reached", 0.0}});
    }
    rec["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    counts[rec["status"].get<std::string>()] += 1;
    if (log) *log << fmt::format("  {:<14} {}\n", rec["status"].get<std::string>(), at.dump());
    points.push_back(rec);
  }
  // map: the first two axes (further axes overlap; the worst status is drawn on top)
  auto coord = [&](const GridAxis& a, std::size_t i, bool& use_log) {
    bool numeric = true;
    double lo = 1e300, hi = 0;
    for (const auto& v : a.values) {
      numeric = numeric && v.is_number();
      if (v.is_number() && v.get<double>() > 0) lo = std::min(lo, v.get<double>()), hi = std::max(hi, v.get<double>());
    }
    bool positive = numeric;
    for (const auto& v : a.values) positive = positive && v.is_number() && v.get<double>() > 0;
    use_log = positive && hi / lo > 100;
    return numeric ? a.values[i].get<double>() : double(i);
  };
  Plot map;
  map.title = fmt::format("{}: stress map", spec.value("name", scene_file.stem().string()));
  bool lx = false, ly = false;
  const char* order[] = {"pass", "checks_failed", "incomplete", "rejected", "non_finite", "error"};
  for (const char* st : order) {
    PlotSeries s{st, {}, {}, {}, {}, true};
    for (const auto& r : points) {
      if (r["status"] != st) continue;
      const auto& ix = r["index"];
      s.x.push_back(coord(axes[0], ix[0].get<std::size_t>(), lx));
      s.y.push_back(axes.size() > 1 ? coord(axes[1], ix[1].get<std::size_t>(), ly) : 0.0);
    }
    if (!s.x.empty()) map.series.push_back(s);
  }
  map.log_x = lx;
  map.log_y = ly;
  map.x_label = axes[0].key + (axes[0].values[0].is_number() ? "" : " (index)");
  map.y_label = axes.size() > 1 ? axes[1].key + (axes[1].values[0].is_number() ? "" : " (index)") : "";
  write_atomic(out_dir / "stress_map.svg", render_svg(map));
  json ax = json::array();
  for (const auto& a : axes) ax.push_back({{"key", a.key}, {"values", a.values}});
  json report = {{"schema", "ktgf.stress/1"},
                 {"generated_by", fmt::format("ktgf {}", KTGF_VERSION)},
                 {"name", spec.value("name", scene_file.stem().string())},
                 {"scene_file", scene_file.string()},
                 {"grid", ax},
                 {"max_seconds", max_s},
                 {"points", points},
                 {"counts", counts},
                 {"plots", {"stress_map.svg"}},
                 {"wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
  write_atomic(out_dir / "stress.json", report.dump(2) + "\n");
  return report;
}

}  // namespace ktgf::harness
