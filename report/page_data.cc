#include "report/page_data.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>

#include "report/printed_comparison.h"
#include "report/value_format.h"

namespace robosim::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Percent-encodes a relative path for an href (keeps '/' and the unreserved characters).
std::string urlPath(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '~' || c == '/') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string anchorOf(const std::string& folder) {
  std::string a = "run-";
  for (const char c : folder) a += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') ? c : '_';
  return a;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 100 || s >= 1e7 ? "%.3g s" : "%.0f s", s);  // never hundreds of digits
  return buf;
}

std::string str(const json& s, const char* key) { return s.contains(key) ? s[key].get<std::string>() : ""; }

// Text with `code` spans (the errata cells are Markdown): [{text, code}].
json codeSegments(const std::string& text) {
  json segs = json::array();
  bool code = false;
  std::string cur;
  for (const char c : text) {
    if (c == '`') {
      if (!cur.empty()) segs.push_back({{"text", cur}, {"code", code}});
      cur.clear();
      code = !code;
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) segs.push_back({{"text", cur}, {"code", code}});
  return segs;
}

struct StatusLook {
  const char* css;
  const char* label;
};

StatusLook statusLook(const std::string& status) {
  static const std::map<std::string, StatusLook> looks = {
      {"ok", {"ok", "ok"}},
      {"checks_failed", {"fail", "checks failed"}},
      {"incomplete", {"warn", "incomplete: checks skipped"}},
      {"simulation_failed", {"error", "simulation failed"}},
      {"output_failed", {"error", "output failed"}},
      {"interrupted", {"warn", "interrupted"}},
      {"timed_out", {"warn", "timed out (--timeout)"}},
  };
  const auto it = looks.find(status);
  return it == looks.end() ? StatusLook{"warn", "unknown"} : it->second;
}

json countsOf(const json& s) {
  int passed = 0, failed = 0, skipped = 0;
  if (s.contains("counts")) {
    passed = s["counts"].value("passed", 0);
    failed = s["counts"].value("failed", 0);
    skipped = s["counts"].value("skipped", 0);
  } else if (s.contains("checks")) {
    for (const auto& c : s["checks"]) {
      if (c.value("skipped", false) || !c.contains("pass") || c["pass"].is_null()) ++skipped;
      else if (c["pass"] == true) ++passed;
      else ++failed;
    }
  }
  return {{"passed", passed}, {"failed", failed}, {"skipped", skipped}};
}

// Parameters that change how a run is computed but not the exercise it solves: the seed's
// printed answers still apply when only these were set.
bool changesTheExercise(const std::string& key) {
  for (const char* numerics : {"integrator", "timing", "control_period", "velocity"}) {
    if (key == numerics) return false;
  }
  return true;
}

// The exercise's data the run changed (sorted), from summary.json's params_set.
std::vector<std::string> changedData(const json& s) {
  std::vector<std::string> keys;
  if (!s.contains("params_set") || !s["params_set"].is_array()) return keys;
  for (const auto& k : s["params_set"]) {
    if (k.is_string() && changesTheExercise(k.get<std::string>())) keys.push_back(k.get<std::string>());
  }
  // Another controller than the exercise's law (--controller): the seed answers the law it prescribes.
  if (s.contains("controller_source") && s["controller_source"] == "--controller" && s.contains("controller") &&
      s["controller"].is_string()) {
    keys.push_back("the controller: " + s["controller"].get<std::string>());
  }
  return keys;
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

// changed: the exercise's data this run changed; the seed's answers are to the exercise's own data,
// so they are shown but not compared, and the table's notes (about the default run) say so.
json valueRow(const std::string& key, const json& v, const ValueAnswer* a, const std::vector<std::string>& changed) {
  json row = {{"key", key}, {"lines", formatLines(v)}, {"unit", a ? a->unit : ""}};
  row["has_printed"] = a && a->printed;
  row["printed"] = a && a->printed ? a->printed->display : "";
  row["where"] = a ? a->where : "";
  row["note"] = a && !a->note.empty() ? (changed.empty() ? a->note : "with the exercise's data: " + a->note) : "";
  row["has_note"] = a && !a->note.empty();
  row["has_erratum"] = a && a->erratum.has_value();
  row["erratum"] = a && a->erratum ? *a->erratum : 0;
  std::string verdict = "none", label, detail;
  if (a && a->printed && !changed.empty()) {
    verdict = "unknown", label = "not compared";
    detail = "this run changed the exercise's data (" + joined(changed) + "); the seed answers the exercise's own";
  } else if (a && a->printed) {
    const Comparison c = comparePrinted(v, *a->printed);
    detail = c.detail;
    if (c.agreement == Agreement::kAgree) {
      verdict = "agree", label = "agrees";
    } else if (c.agreement == Agreement::kNotComparable) {
      verdict = "unknown", label = "not compared";
    } else if (a->erratum) {
      verdict = "erratum", label = "differs: erratum " + std::to_string(*a->erratum);
    } else {
      verdict = "differs", label = "differs, no erratum recorded";
    }
  }
  row["verdict"] = verdict;
  row["verdict_label"] = label;
  row["verdict_detail"] = detail;
  row["is_erratum"] = verdict == "erratum";
  row["is_differs_or_unknown"] = verdict == "differs" || verdict == "unknown";  // the reason beside it, not only a tooltip
  row["is_verdict_text"] = verdict == "agree" || verdict == "differs" || verdict == "unknown";
  // An agreeing value may still have an erratum beside it (a misprint nearby): link it too.
  row["see_erratum"] = verdict != "erratum" && a && a->erratum.has_value();
  return row;
}

json checkRow(const json& c) {
  const bool skipped = c.value("skipped", false) || !c.contains("pass") || c["pass"].is_null();
  const bool pass = !skipped && c["pass"] == true;
  const bool required = skipped && c.value("required", false);
  // A skipped check has no numbers: blank, not "null".
  auto fmt = [&](const char* k) { return c.contains(k) && !c[k].is_null() ? formatInline(c[k]) : ""; };
  return {{"name", c["name"].get<std::string>()},
          {"result", skipped ? "skip" : pass ? "pass" : "fail"},
          {"result_label", skipped ? (required ? "skipped (required)" : "skipped") : pass ? "pass" : "fail"},
          {"expected", fmt("expected")},
          {"actual", fmt("actual")},
          {"error", fmt("error")},
          {"tol", fmt("tol")},
          {"source", str(c, "source")},
          {"reason", str(c, "reason")},
          {"has_reason", !str(c, "reason").empty()}};
}

std::string relativeHref(const fs::path& target, const fs::path& html_dir) {
  const fs::path rel = target.lexically_relative(html_dir);
  return rel.empty() ? "file://" + urlPath(target.generic_string()) : urlPath(rel.generic_string());
}

// The card's title block: names, the exercise, the robot, the status and the check counts.
void addIdentity(json& card, const RunFolder& r, const SeedAnswers& answers, const ScenarioAnswers* sa, const json& counts) {
  const json& s = r.summary;
  card["name"] = r.name;
  card["anchor"] = anchorOf(r.name);
  card["scenario"] = s["scenario"].get<std::string>();
  card["seed"] = str(s, "seed");
  card["seed_title"] = answers.seedTitle(str(s, "seed"));
  card["exercise"] = sa ? sa->exercise : "";
  card["has_exercise"] = sa && !sa->exercise.empty();
  std::string robot = str(s, "robot");
  if (robot.empty() && sa) robot = sa->robot;
  if (robot.empty()) robot = fs::path(str(s, "model")).stem().string();
  card["robot"] = robot;
  card["controller"] = str(s, "controller");
  const std::string status = s.contains("status") ? s["status"].get<std::string>() : "";
  const StatusLook look = statusLook(status);
  card["status"] = status.empty() ? "unknown" : status;
  card["status_class"] = look.css;
  card["status_label"] = look.label;
  card["error"] = str(s, "error");
  card["has_error"] = !str(s, "error").empty();
  card["passed"] = counts["passed"];
  card["failed"] = counts["failed"];
  card["skipped"] = counts["skipped"];
  card["failed_zero"] = counts["failed"] == 0;
  card["skipped_zero"] = counts["skipped"] == 0;
}

// Wall time: the whole run when the summary has `timing`, else the simulation's wall_s.
void addTiming(json& card, const json& s) {
  json timing = json::array();
  if (s.contains("timing")) {
    // The phases in the order they run (app/cli.cc); a key this list does not know is shown as
    // written, seconds when it ends in _s.
    const std::vector<std::pair<std::string, std::string>> known = {
        {"simulate_s", "simulate"},          {"evaluate_s", "checks (with reruns)"}, {"log_s", "log.csv"},
        {"render_setup_s", "render set-up"}, {"video_draw_s", "video frames"},       {"video_encode_wait_s", "encoder wait"},
        {"final_png_s", "final.png"},        {"plots_s", "plots"},                    {"total_s", "total"}};
    const json& t = s["timing"];
    for (const auto& [k, label] : known) {
      // A phase the run did not have (no video with --render png) is left out, not shown as 0 s.
      const bool always = k == "simulate_s" || k == "total_s";
      if (t.contains(k) && t[k].is_number() && (always || t[k].get<double>() > 0)) {
        timing.push_back({{"label", label}, {"value", seconds(t[k].get<double>())}});
      }
    }
    if (t.contains("video_frames") && t["video_frames"].is_number_integer() && t["video_frames"].get<long>() > 0) {
      timing.push_back({{"label", "frames"}, {"value", std::to_string(t["video_frames"].get<long>())}});
    }
    for (auto it = t.begin(); it != t.end(); ++it) {
      bool listed = it.key() == "video_frames";
      for (const auto& kv : known) listed = listed || kv.first == it.key();
      if (listed || !it->is_number()) continue;
      const bool secs = it.key().size() > 2 && it.key().compare(it.key().size() - 2, 2, "_s") == 0;
      timing.push_back({{"label", it.key()}, {"value", secs ? seconds(it->get<double>()) : it->dump()}});
    }
  }
  card["timing"] = timing;
  card["has_timing"] = !timing.empty();
  if (s.contains("timing") && s["timing"].contains("total_s")) {
    card["wall"] = seconds(s["timing"]["total_s"].get<double>());
    card["wall_title"] = "the whole run: simulation, plots, final.png and video";
  } else if (s.contains("wall_s")) {
    card["wall"] = seconds(s["wall_s"].get<double>());
    card["wall_title"] = "the simulation alone (wall_s); renders excluded";
  } else {
    card["wall"] = "";
    card["wall_title"] = "";
  }
}

// What ran: the plug-ins (which library, exactly, and how the exercise graded it) and the times.
void addMeta(json& card, const json& s) {
  json meta = json::array();
  auto addMeta = [&](const char* label, const char* key, const char* unit) {
    if (s.contains(key)) meta.push_back({{"label", label}, {"value", formatInline(s[key]) + unit}});
  };
  if (s.contains("exercise_plugin") && s["exercise_plugin"].is_object()) {
    const json& p = s["exercise_plugin"];
    const std::string version = str(p, "version");
    meta.push_back({{"label", "exercise plug-in"},
                    {"value", fs::path(str(p, "file")).filename().string() + (version.empty() ? "" : " " + version) +
                                  " (sha256 " + str(p, "sha256").substr(0, 12) + "…)"}});
  }
  if (s.contains("plugin") && s["plugin"].is_object()) {
    const json& p = s["plugin"];
    const std::string file = str(p, "file"), version = str(p, "version"), sha = str(p, "sha256");
    meta.push_back({{"label", "plug-in"},
                    {"value", fs::path(file).filename().string() + " (" + str(p, "name") + (version.empty() ? "" : " " + version) +
                                  "; sha256 " + sha.substr(0, 12) + "…; " + str(p, "graded_as") + ")"}});
    if (p.contains("compute_allocations") && p["compute_allocations"].is_number() && p["compute_allocations"].get<long>() > 0) {
      meta.push_back({{"label", "heap allocations in compute()"}, {"value", formatInline(p["compute_allocations"])}});
    }
  }
  addMeta("dt", "dt", " s");
  addMeta("duration of a trial", "duration", " s");
  addMeta("trials", "trials", "");
  addMeta("steps", "steps", "");
  card["meta"] = meta;
}

// The pictures and the files: the model, final.png, the video, the plots and their data.
void addFiles(json& card, const RunFolder& r, const fs::path& html_dir, const std::string& prefix) {
  const std::string model = str(r.summary, "model");
  card["model"] = model;
  card["has_model_href"] = r.model_file.has_value();
  card["model_href"] = r.model_file ? relativeHref(*r.model_file, html_dir) : "";
  card["has_final_png"] = r.has_final_png;
  card["final_png"] = prefix + "final.png";
  card["has_video"] = r.has_video;
  card["video"] = prefix + "rollout.mp4";
  json plots = json::array();
  for (const auto& p : r.plots) {
    plots.push_back({{"href", prefix + urlPath(p)}, {"title", fs::path(p).stem().string()}, {"file", fs::path(p).filename().string()}});
  }
  card["plots"] = plots;
  card["has_plots"] = !plots.empty();
  // The interactive charts' data, inside a <script type="application/json">: every '<' escaped, so
  // that no text in it ("</script>", "<!--") can end the element.
  card["has_plot_data"] = !r.plot_data.is_null() && !plots.empty();
  std::string plot_data = r.plot_data.is_null() ? "" : r.plot_data.dump();
  for (size_t at = plot_data.find('<'); at != std::string::npos; at = plot_data.find('<', at)) plot_data.replace(at, 1, "\\u003c");
  card["plot_data"] = plot_data;
  card["has_plot_data_problem"] = !r.plot_data_problem.empty();
  card["plot_data_problem"] = r.plot_data_problem;
  json files = json::array();
  files.push_back({{"label", "summary.json"}, {"href", prefix + "summary.json"}});
  if (r.has_log) files.push_back({{"label", "log.csv"}, {"href", prefix + "log.csv"}});
  card["files"] = files;
}

// The numbers: values (the seed's printed ones first), checks, notes, parameters and errata.
void addResults(json& card, const json& s, const SeedAnswers& answers, const ScenarioAnswers* sa) {
  json values = json::array();
  const json no_values = json::object();
  const json& v = s.contains("values") ? s["values"] : no_values;
  const std::vector<std::string> changed = changedData(s);
  if (sa) {
    for (const auto& a : sa->values) {
      if (v.contains(a.key)) values.push_back(valueRow(a.key, v[a.key], &a, changed));
    }
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!sa || !sa->find(it.key())) values.push_back(valueRow(it.key(), *it, nullptr, changed));
  }
  card["data_changed"] = joined(changed);
  card["has_data_changed"] = !changed.empty();
  card["values"] = values;
  card["has_values"] = !values.empty();
  json checks = json::array();
  if (s.contains("checks")) {
    for (const auto& c : s["checks"]) checks.push_back(checkRow(c));
  }
  card["checks"] = checks;
  card["has_checks"] = !checks.empty();
  json notes = s.contains("notes") ? s["notes"] : json::array();
  card["notes"] = notes;
  card["has_notes"] = !notes.empty();
  json params = json::array();
  if (s.contains("params")) {
    for (auto it = s["params"].begin(); it != s["params"].end(); ++it) {
      params.push_back({{"key", it.key()}, {"value", formatInline(*it)}});
    }
  }
  card["params"] = params;
  card["has_params"] = !params.empty();
  card["param_count"] = params.size();
  json errata = json::array();
  for (const auto& e : answers.errata) {
    for (const auto& n : e.scenarios) {
      if (n == str(s, "scenario")) errata.push_back({{"id", e.id}});
    }
  }
  card["errata"] = errata;
  card["has_errata"] = !errata.empty();
}

json runCard(const RunFolder& r, const SeedAnswers& answers, const fs::path& html_dir, const json& counts) {
  const ScenarioAnswers* sa = answers.findScenario(r.summary["scenario"].get<std::string>());
  std::string prefix = relativeHref(r.dir, html_dir);
  prefix = prefix == "." ? "" : prefix + "/";
  json card;
  addIdentity(card, r, answers, sa, counts);
  addTiming(card, r.summary);
  addMeta(card, r.summary);
  addFiles(card, r, html_dir, prefix);
  addResults(card, r.summary, answers, sa);
  return card;
}

}  // namespace

json pageData(const std::vector<RunFolder>& runs, const SeedAnswers& answers, const fs::path& html_dir_in, bool single) {
  std::error_code ec;
  fs::path html_dir = fs::weakly_canonical(fs::absolute(html_dir_in), ec);
  if (ec) html_dir = fs::absolute(html_dir_in);
  json page;
  page["single"] = single;
  page["title"] = single && runs.size() == 1 ? "robosim: " + runs[0].name : "robosim: scenario report";
  int passed = 0, failed = 0, skipped = 0, not_ok = 0;
  double wall_sum_s = 0;
  json cards = json::array();
  std::map<std::string, std::string> anchor_of_scenario;
  for (const auto& r : runs) {
    const json counts = countsOf(r.summary);
    passed += counts["passed"].get<int>();
    failed += counts["failed"].get<int>();
    skipped += counts["skipped"].get<int>();
    const json& s = r.summary;
    if (s.contains("timing") && s["timing"].contains("total_s") && s["timing"]["total_s"].is_number()) {
      wall_sum_s += s["timing"]["total_s"].get<double>();
    } else if (s.contains("wall_s") && s["wall_s"].is_number()) {
      wall_sum_s += s["wall_s"].get<double>();
    }
    cards.push_back(runCard(r, answers, html_dir, counts));
    if (cards.back()["status"] != "ok") ++not_ok;
    anchor_of_scenario.emplace(cards.back()["scenario"].get<std::string>(), cards.back()["anchor"].get<std::string>());
  }
  page["runs"] = cards;
  page["totals"] = {{"runs", runs.size()}, {"runs_plural", runs.size() != 1}, {"passed", passed}, {"failed", failed}, {"skipped", skipped},
                    {"not_ok", not_ok}, {"all_ok", not_ok == 0},
                    {"failed_zero", failed == 0}, {"skipped_zero", skipped == 0}, {"wall_sum", seconds(wall_sum_s)}};
  // The run command's own clock (scripts/robosim.sh writes run_timing.json beside the runs): the
  // runs go side by side, so the elapsed time is less than their sum.
  if (!single) {
    std::ifstream f(html_dir / "run_timing.json");
    const json t = f ? json::parse(f, nullptr, false) : json();
    if (t.is_object() && t.contains("elapsed_s") && t["elapsed_s"].is_number()) {
      page["totals"]["elapsed"] = seconds(t["elapsed_s"].get<double>());
      // A count of parallel jobs a machine can have; anything else (a hand-edited 99999999999) is 1.
      const bool jobs_ok = t.contains("jobs") && t["jobs"].is_number_unsigned() && t["jobs"].get<unsigned long long>() >= 1 &&
                           t["jobs"].get<unsigned long long>() <= 4096;
      page["totals"]["jobs"] = jobs_ok ? t["jobs"].get<int>() : 1;
    }
  }

  json errata = json::array();
  std::vector<const Erratum*> sorted;
  for (const auto& e : answers.errata) sorted.push_back(&e);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Erratum* a, const Erratum* b) { return a->id < b->id; });
  for (const Erratum* e : sorted) {
    json scen = json::array();
    for (const auto& n : e->scenarios) {
      const auto it = anchor_of_scenario.find(n);
      scen.push_back({{"name", n}, {"has_href", it != anchor_of_scenario.end()},
                      {"href", it != anchor_of_scenario.end() ? "#" + it->second : ""}});
    }
    errata.push_back({{"id", e->id},
                      {"seed", e->seed},
                      {"seed_title", answers.seedTitle(e->seed)},
                      {"scenarios", scen},
                      {"where", codeSegments(e->where)},
                      {"says", codeSegments(e->says)},
                      {"correct", codeSegments(e->correct)}});
  }
  page["errata"] = errata;
  page["has_errata"] = !errata.empty();
  return page;
}

}  // namespace robosim::report
