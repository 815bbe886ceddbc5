#include "ktgf/harness/commands.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "ktgf/harness/compare.hpp"
#include "ktgf/harness/io.hpp"
#include "ktgf/harness/run.hpp"
#include "ktgf/harness/validation.hpp"

namespace ktgf::harness {

namespace fs = std::filesystem;

namespace {

const char* usage =
    "usage: ktgf <command> [options]\n"
    "  list [--json|--markdown] [--family F]   the closure catalogue with metadata\n"
    "  eval [--input FILE]                      evaluate a closure: JSON on stdin (or FILE) -> JSON on stdout\n"
    "  validate [--out DIR] [--reference DIR] [--full]\n"
    "                                           the validation suite; writes DIR/validation.json (default reports/)\n"
    "  run SCENE.json [--out DIR] [--set path.to.key=value ...]\n"
    "                                           run a DEM scene; writes DIR/summary.json and DIR/series.csv\n"
    "  compare COMPARISON.json [--out DIR]      runs against a reference, closure selection -> DIR/report.json + SVGs\n"
    "  sweep SCENE.json --param K --values [..] --metric PATH [--reference finest|PATH] [--x value|inverse|PATH]\n"
    "        (or sweep SWEEP.json [--full]) [--out DIR]  resolution ladder: cost, error, observed order -> DIR/sweep.json + SVGs\n"
    "  stress SCENE.json --grid K=[..] ... [--max-seconds S] (or stress STRESS.json [--full]) [--out DIR]\n"
    "                                           stress map: finite, bounded, conservative per point -> DIR/stress.json\n";

std::string markdown_escape(std::string_view s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}

std::string range_text(const json& v) {
  auto side = [](const json& x) { return x.is_null() ? std::string("inf") : fmt::format("{:g}", x.get<double>()); };
  std::string lo = v[0].is_null() ? "-inf" : side(v[0]);
  return fmt::format("[{}, {}]", lo, side(v[1]));
}

}  // namespace

int cmd_list(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::string mode = "text", family;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--json") mode = "json";
    else if (args[i] == "--markdown") mode = "markdown";
    else if (args[i] == "--family" && i + 1 < args.size()) family = args[++i];
    else {
      err << "ktgf list: unknown option '" << args[i] << "'\n";
      return 2;
    }
  }
  json cat = catalogue_json();
  if (!family.empty()) {
    json kept = json::array();
    for (auto& m : cat["models"])
      if (m["family"] == family) kept.push_back(m);
    if (kept.empty()) {
      err << "ktgf list: unknown family '" << family << "'\n";
      return 2;
    }
    cat["models"] = kept;
  }
  if (mode == "json") {
    out << cat.dump(2) << "\n";
    return 0;
  }
  if (mode == "markdown") {
    if (family.empty()) {
      out << "#### Glossary of inputs (SI)\n\n| symbol | unit | meaning |\n|---|---|---|\n";
      for (const auto& g : cat["glossary"])
        out << fmt::format("| `{}` | {} | {} |\n", g["name"].get<std::string>(), g["unit"].get<std::string>(),
                           markdown_escape(g["meaning"].get<std::string>()));
      out << fmt::format("\n{} closures in {} families.\n", cat["models"].size(), registry::families().size());
    }
    std::string fam;
    for (const auto& m : cat["models"]) {
      if (m["family"] != fam) {
        fam = m["family"].get<std::string>();
        out << fmt::format("\n#### `{}`\n\n", fam);
        out << "| id | name | output [unit] | inputs (validity) | reference |\n|---|---|---|---|---|\n";
      }
      std::string ins;
      for (const auto& in : m["inputs"]) {
        if (!ins.empty()) ins += ", ";
        ins += in["name"].get<std::string>();
        if (in.contains("valid")) ins += " " + range_text(in["valid"]);
        if (in["optional"].get<bool>()) ins += " (optional)";
      }
      const auto& r = m["reference"];
      out << fmt::format("| `{}` | {} | `{}` [{}] | {} | {} ({}) |\n", m["id"].get<std::string>(),
                         markdown_escape(m["name"].get<std::string>()), m["output"].get<std::string>(),
                         m["units"].get<std::string>(), markdown_escape(ins),
                         markdown_escape(r["authors"].get<std::string>()), r["year"].get<int>());
    }
    return 0;
  }
  for (const auto& m : cat["models"])
    out << fmt::format("{:<44} {:<8} [{}]  {}\n", m["id"].get<std::string>(), m["output"].get<std::string>(),
                       m["units"].get<std::string>(), m["name"].get<std::string>());
  out << fmt::format("{} closures\n", cat["models"].size());
  return 0;
}

int cmd_eval(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  try {
    std::string input_file;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--input" && i + 1 < args.size()) input_file = args[++i];
      else throw Error("ktgf eval: unknown option '" + args[i] + "'");
    }
    json req;
    if (!input_file.empty()) req = read_json_file(input_file);
    else {
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      try {
        req = json::parse(text);
      } catch (const json::parse_error& e) {
        throw Error(std::string("stdin: invalid JSON: ") + e.what());
      }
    }
    if (!req.is_object()) throw Error("input: expected a JSON object");
    require_keys(req, {"closure", "params", "points", "policy"}, "");
    if (!req.contains("closure") || !req["closure"].is_string()) throw Error("closure: expected a closure id string");
    if (!req.contains("points")) throw Error("points: missing");
    const std::string id = req["closure"].get<std::string>();
    const auto& entry = registry::get(id);
    auto params = registry::resolve(entry, params_from_json(req.value("params", json::object()), "params"));
    auto points = points_from_json(req["points"], "points");
    ValidityPolicy policy = ValidityPolicy::count;
    if (req.contains("policy")) {
      if (!req["policy"].is_string()) throw Error("policy: expected a string");
      policy = policy_from_string(req["policy"].get<std::string>(), "policy");
    }
    auto r = registry::evaluate(entry, params, points, policy);
    json o = {{"closure", id}, {"output", entry.output}, {"units", entry.unit}, {"values", r.values},
              {"out_of_validity", r.out_of_validity}};
    out << o.dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    err << "ktgf eval: " << e.what() << "\n";
    return 1;
  }
}

int cmd_validate(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ValidationOptions opt;
  opt.reference_dir = fs::path(KTGF_SOURCE_DIR) / "reference_data";
  opt.out_dir = "reports";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out" && i + 1 < args.size()) opt.out_dir = args[++i];
    else if (args[i] == "--reference" && i + 1 < args.size()) opt.reference_dir = args[++i];
    else if (args[i] == "--full") opt.full = true;
    else {
      err << "ktgf validate: unknown option '" << args[i] << "'\n";
      return 2;
    }
  }
  try {
    out << fmt::format("ktgf {} validation suite (reference data: {})\n", KTGF_VERSION, opt.reference_dir.string());
    json rep = run_validation(opt, out);
    const auto& s = rep["summary"];
    out << fmt::format("total: {} passed, {} failed in {:.1f} s; report: {}\n", s["passed"].get<std::size_t>(),
                       s["failed"].get<std::size_t>(), s["wall_seconds"].get<double>(),
                       (opt.out_dir / "validation.json").string());
    return s["failed"].get<std::size_t>() == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    err << "ktgf validate: " << e.what() << "\n";
    return 1;
  }
}

int run_cli(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << usage;
    return 2;
  }
  const std::string cmd = argv[1];
  std::vector<std::string> args(argv + 2, argv + argc);
  if (cmd == "list") return cmd_list(args, std::cout, std::cerr);
  if (cmd == "eval") return cmd_eval(args, std::cin, std::cout, std::cerr);
  if (cmd == "validate") return cmd_validate(args, std::cout, std::cerr);
  if (cmd == "run") return cmd_run(args, std::cout, std::cerr);
  if (cmd == "compare") return cmd_compare(args, std::cout, std::cerr);
  if (cmd == "sweep") return cmd_sweep(args, std::cout, std::cerr);
  if (cmd == "stress") return cmd_stress(args, std::cout, std::cerr);
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    std::cout << usage;
    return 0;
  }
  std::cerr << "ktgf: unknown command '" << cmd << "'\n" << usage;
  return 2;
}

}  // namespace ktgf::harness
