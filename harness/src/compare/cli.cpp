// The command-line front ends of compare / sweep / stress.
#include <fmt/format.h>

#include <ostream>

#include "ktgf/harness/compare.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

json parse_value(const std::string& text, const std::string& what) {
  try {
    return json::parse(text);
  } catch (const json::parse_error&) {
    throw Error(fmt::format("{}: '{}' is not JSON (e.g. [1e-4, 5e-5])", what, text));
  }
}

std::string fmt_num(const json& v) { return v.is_number() ? fmt::format("{:.4g}", v.get<double>()) : std::string("-"); }

void print_report(const json& rep, std::ostream& out) {
  out << fmt::format("{}: reference '{}'\n", rep["name"].get<std::string>(), rep["reference"].get<std::string>());
  for (const auto& m : rep["metrics"]) {
    out << fmt::format("  {} ({}, {} level, tolerance {:g})\n", m["name"].get<std::string>(), m["kind"].get<std::string>(),
                       m["level"].get<std::string>(), m["tolerance"].get<double>());
    for (const auto& r : m["runs"]) {
      if (!r["available"].get<bool>()) continue;
      out << fmt::format("    {:<4} {:<24} error {:<10} {}\n", r["pass"].get<bool>() ? "ok" : "FAIL",
                         r["run"].get<std::string>(), fmt_num(r["error"]),
                         r["exceeds_noise"].get<bool>() ? "exceeds the noise" : "within the noise");
    }
  }
  const auto& sel = rep["selection"];
  out << "  selection (" << sel["cost"].get<std::string>() << "):\n";
  for (const auto& c : sel["candidates"])
    out << fmt::format("    {:<4} {:<24} mean err/tol {:<8} fluct err/tol {:<8} cost {:.3g}\n",
                       c["pass"].get<bool>() ? "ok" : "FAIL", c["label"].get<std::string>(),
                       fmt_num(c["mean_error_over_tolerance"]), fmt_num(c["fluctuation_error_over_tolerance"]),
                       c["cost"].get<double>());
  out << "  cheapest passing: "
      << (sel["cheapest_passing"].is_null() ? std::string("none") : sel["cheapest_passing"].get<std::string>()) << "\n";
}

}  // namespace

int cmd_compare(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    std::string file;
    fs::path dir;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--out" && i + 1 < args.size()) dir = args[++i];
      else if (!args[i].empty() && args[i][0] != '-' && file.empty()) file = args[i];
      else throw Error("unknown option '" + args[i] + "'");
    }
    if (file.empty()) throw Error("usage: ktgf compare COMPARISON.json [--out DIR]");
    if (dir.empty()) dir = fs::path("reports") / "compare" / fs::path(file).stem();
    const json rep = run_comparison_file(file, dir, &out);
    print_report(rep, out);
    out << "  wrote " << (dir / "report.json").string() << " and the SVGs next to it\n";
    return 0;
  } catch (const std::exception& e) {
    err << "ktgf compare: " << e.what() << "\n";
    return 1;
  }
}

int cmd_sweep(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    std::string file;
    fs::path dir;
    json cli = json::object(), sets = json::array();
    json metric = json::object();
    bool full = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const bool more = i + 1 < args.size();
      if (args[i] == "--out" && more) dir = args[++i];
      else if (args[i] == "--full") full = true;
      else if (args[i] == "--param" && more) cli["param"] = args[++i];
      else if (args[i] == "--values" && more) cli["values"] = parse_value(args[++i], "--values");
      else if (args[i] == "--metric" && more) metric["path"] = args[++i];
      else if (args[i] == "--reference" && more) {
        const std::string r = args[++i];
        metric["reference"] = r == "finest" ? json("finest") : json({{"path", r}});
      } else if (args[i] == "--x" && more) {
        const std::string x = args[++i];
        cli["x"] = (x == "value" || x == "inverse" || x == "last") ? json(x) : json({{"path", x}});
      } else if (args[i] == "--replicas" && more) cli["replicas"] = parse_value(args[++i], "--replicas");
      else if (args[i] == "--expected-order" && more) metric["expected_order"] = parse_value(args[++i], "--expected-order");
      else if (args[i] == "--set" && more) sets.push_back(args[++i]);
      else if (!args[i].empty() && args[i][0] != '-' && file.empty()) file = args[i];
      else throw Error("unknown option '" + args[i] + "'");
    }
    if (file.empty())
      throw Error("usage: ktgf sweep SCENE.json --param KEY --values [..] --metric PATH [--reference finest|PATH] "
                  "[--x value|inverse|PATH] [--replicas K] [--set k=v] --out DIR   (or ktgf sweep SWEEP.json [--full] --out DIR)");
    json spec = read_json_file(file);
    if (full && !spec.contains("param")) throw Error("--full takes a sweep file (with a \"full\" block), not a scene file");
    spec = with_full_block(std::move(spec), full);
    fs::path base = fs::path(file).parent_path();
    if (!spec.contains("param")) {  // a scene file: the sweep comes from the options
      json s = cli;
      s["scene"] = fs::absolute(file).string();
      if (!sets.empty()) s["set"] = sets;
      if (!metric.empty()) s["metrics"] = json::array({metric});
      spec = s;
    } else if (!cli.empty() || !metric.empty()) {
      throw Error(file + ": a sweep file takes no --param/--values/--metric options");
    }
    if (dir.empty()) dir = fs::path("reports") / "sweep" / fs::path(file).stem();
    const json rep = run_sweep(spec, base, dir, &out);
    for (const auto& m : rep["metrics"]) {
      out << fmt::format("{}: observed order {} (pairwise:", m["name"].get<std::string>(), fmt_num(m["observed_order"]));
      for (const auto& p : m["pairwise_orders"]) out << " " << fmt_num(p);
      out << ")\n";
      for (const auto& r : m["rungs"])
        out << fmt::format("    x {:<12} error {:<12} cost {:.3g}\n", fmt_num(r["x"]), fmt_num(r["error"]), r["cost"].get<double>());
    }
    out << "  wrote " << (dir / "sweep.json").string() << ", convergence.svg, work_precision.svg\n";
    return rep["pass"].get<bool>() ? 0 : 1;
  } catch (const std::exception& e) {
    err << "ktgf sweep: " << e.what() << "\n";
    return 1;
  }
}

int cmd_stress(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    std::string file;
    fs::path dir;
    json grid = json::array(), sets = json::array();
    double max_s = 0;
    bool full = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const bool more = i + 1 < args.size();
      if (args[i] == "--out" && more) dir = args[++i];
      else if (args[i] == "--full") full = true;
      else if (args[i] == "--grid" && more) {
        const std::string g = args[++i];
        const auto eq = g.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--grid: expected key=[v1, v2, ...], got '" + g + "'");
        grid.push_back({{"key", g.substr(0, eq)}, {"values", parse_value(g.substr(eq + 1), "--grid " + g.substr(0, eq))}});
      } else if (args[i] == "--set" && more) sets.push_back(args[++i]);
      else if (args[i] == "--max-seconds" && more) max_s = parse_value(args[++i], "--max-seconds").get<double>();
      else if (!args[i].empty() && args[i][0] != '-' && file.empty()) file = args[i];
      else throw Error("unknown option '" + args[i] + "'");
    }
    if (file.empty())
      throw Error("usage: ktgf stress SCENE.json --grid key=[..] [--grid ...] [--set k=v] [--max-seconds S] --out DIR "
                  "(or ktgf stress STRESS.json [--full] --out DIR)");
    json spec = read_json_file(file);
    if (full && !spec.contains("grid")) throw Error("--full takes a stress file (with a \"full\" block), not a scene file");
    spec = with_full_block(std::move(spec), full);
    const fs::path base = fs::path(file).parent_path();
    if (!spec.contains("grid")) {
      json s = {{"scene", fs::absolute(file).string()}, {"grid", grid}};
      if (!sets.empty()) s["set"] = sets;
      spec = s;
    } else if (!grid.empty()) {
      throw Error(file + ": a stress file takes no --grid options");
    }
    if (max_s > 0) spec["max_seconds"] = max_s;
    if (dir.empty()) dir = fs::path("reports") / "stress" / fs::path(file).stem();
    const json rep = run_stress(spec, base, dir, &out);
    out << "counts: " << rep["counts"].dump() << "\n  wrote " << (dir / "stress.json").string() << " and stress_map.svg\n";
    return 0;
  } catch (const std::exception& e) {
    err << "ktgf stress: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ktgf::harness
