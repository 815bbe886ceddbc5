// `ktgf run`: load, override, validate, run a scene; write summary.json and series.csv atomically.
#include <fmt/format.h>

#include <csignal>
#include <ostream>

#include "ktgf/harness/run.hpp"
#include "scene.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

void write_outputs(const fs::path& dir, const RunOutput& r) {
  fs::create_directories(dir);
  write_atomic(dir / "series.csv", r.series_csv);
  write_atomic(dir / "summary.json", r.summary.dump(2) + "\n");
  if (!r.checks_svg.empty()) write_atomic(dir / "checks.svg", r.checks_svg);
  if (!r.series_svg.empty()) write_atomic(dir / "series.svg", r.series_svg);
}

}  // namespace

RunOutput run_scene(const json& scene, const std::atomic<bool>* stop, bool progress) {
  const std::string kind = scene.at("scene").get<std::string>();
  const run::SceneKind* sk = nullptr;
  for (const auto& k : run::kinds())
    if (k.name == kind) sk = &k;
  if (!sk) throw Error("scene: unknown scene kind '" + kind + "'");
  run::Context ctx(scene, stop, progress);
  json results = json::object(), checks = json::array();
  const bool complete = sk->run(ctx, results, checks);
  ctx.finish_progress();
  const double secs = ctx.elapsed();
  bool all_pass = true;
  for (const auto& c : checks) all_pass = all_pass && c.value("pass", false);
  RunOutput out;
  out.summary = {{"schema", "ktgf.dem_summary/1"},
                 {"scene", kind},
                 {"description", sk->description},
                 {"complete", complete},
                 {"config", scene},
                 {"results", results},
                 {"checks", checks},
                 {"all_checks_pass", all_pass && complete},
                 {"warnings", ctx.warnings},
                 {"run_time_s", secs},
                 {"particle_steps", ctx.particle_steps},
                 {"particle_steps_per_s", secs > 0 ? double(ctx.particle_steps) / secs : 0.0}};
  out.series_csv = ctx.series.csv();
  out.checks_svg = checks_svg(out.summary);
  if (!ctx.series.rows.empty()) out.series_svg = series_svg(ctx.series.columns, ctx.series.rows, kind + ": series.csv");
  return out;
}

int cmd_run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    std::string file;
    fs::path out_dir;
    std::vector<std::string> sets;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--out" && i + 1 < args.size()) out_dir = args[++i];
      else if (args[i] == "--set" && i + 1 < args.size()) sets.push_back(args[++i]);
      else if (!args[i].empty() && args[i][0] != '-' && file.empty()) file = args[i];
      else throw Error("unknown option '" + args[i] + "'");
    }
    if (file.empty()) throw Error("usage: ktgf run SCENE.json [--out DIR] [--set path.to.key=value ...]");
    json user = read_json_file(file);
    for (const auto& s : sets) apply_set(user, s);
    const json scene = resolve_scene(user);
    if (out_dir.empty()) out_dir = fs::path("runs") / fs::path(file).stem();
    g_stop.store(false);
    auto old = std::signal(SIGINT, on_sigint);
    RunOutput r;
    try {
      r = run_scene(scene, &g_stop, true);
    } catch (...) {
      std::signal(SIGINT, old);
      throw;
    }
    std::signal(SIGINT, old);
    write_outputs(out_dir, r);
    const auto& s = r.summary;
    // a scene that stopped itself (e.g. a non-finite solution) says why in results.stopped_reason
    const auto& res = s["results"];
    const bool stopped = res.contains("stopped_reason") && res["stopped_reason"].is_string();
    out << fmt::format("{}: {} in {:.2f} s ({:.3g} particle-steps/s)\n", s["scene"].get<std::string>(),
                       s["complete"].get<bool>() ? "complete"
                       : stopped                 ? "STOPPED: " + res["stopped_reason"].get<std::string>()
                                                 : std::string("INTERRUPTED"),
                       s["run_time_s"].get<double>(), s["particle_steps_per_s"].get<double>());
    for (const auto& c : s["checks"])
      out << fmt::format("  {:<4} {:<48} measured {:<12.6g} reference {:<12.6g} rel.err {:+.2e} (tol {:.1e})\n",
                         c["pass"].get<bool>() ? "ok" : "FAIL", c["name"].get<std::string>(), c["measured"].get<double>(),
                         c["reference"].get<double>(), c["rel_error"].get<double>(), c["tolerance"].get<double>());
    out << "  wrote " << (out_dir / "summary.json").string() << ", series.csv, checks.svg and series.svg\n";
    if (!s["complete"].get<bool>()) return stopped ? 1 : 130;
    return s["all_checks_pass"].get<bool>() ? 0 : 1;
  } catch (const std::exception& e) {
    err << "ktgf run: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ktgf::harness
