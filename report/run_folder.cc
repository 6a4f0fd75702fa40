#include "report/run_folder.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/bounded_file.h"
#include "report/embedded_files.h"

namespace robosim::report {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0;
}

// The page reads these fields; a wrong type is the file's fault, named with the file.
void checkSummary(const json& s, const std::string& file) {
  auto bad = [&](const std::string& field, const std::string& want) {
    throw std::runtime_error(file + ": '" + field + "' must be " + want);
  };
  if (!s.is_object()) throw std::runtime_error(file + ": not a JSON object");
  if (!s.contains("scenario") || !s["scenario"].is_string()) bad("scenario", "a string");
  for (const char* k : {"seed", "model", "controller", "status", "error", "robot"}) {
    if (s.contains(k) && !s[k].is_string()) bad(k, "a string");
  }
  for (const char* k : {"wall_s", "dt", "duration", "trials", "steps"}) {
    if (s.contains(k) && !s[k].is_number()) bad(k, "a number");
  }
  // Ranges a real run keeps, so that a hand-edited figure cannot wrap or print 300 digits.
  if (s.contains("wall_s") && !(s["wall_s"].get<double>() >= 0 && s["wall_s"].get<double>() <= 1e9)) {
    bad("wall_s", "a number of seconds within 0..1e9");
  }
  for (const char* k : {"values", "params", "counts", "timing"}) {
    if (s.contains(k) && !s[k].is_object()) bad(k, "an object");
  }
  for (const char* k : {"checks", "notes", "outputs"}) {
    if (s.contains(k) && !s[k].is_array()) bad(k, "a list");
  }
  if (s.contains("counts")) {
    for (const char* k : {"passed", "failed", "skipped"}) {
      if (!s["counts"].contains(k)) continue;
      const json& n = s["counts"][k];
      if (!n.is_number_integer() || n.get<long long>() < 0 || n.get<long long>() > 1000000000) {
        bad(std::string("counts.") + k, "an integer within 0..1e9");
      }
    }
  }
  if (s.contains("timing")) {
    for (auto it = s["timing"].begin(); it != s["timing"].end(); ++it) {
      if (!it->is_number() || !(it->get<double>() >= 0 && it->get<double>() <= 1e9)) {
        bad("timing." + it.key(), "a number of seconds within 0..1e9");
      }
    }
  }
  if (s.contains("checks")) {
    for (std::size_t i = 0; i < s["checks"].size(); ++i) {
      const json& c = s["checks"][i];
      const std::string at = "checks[" + std::to_string(i) + "]";
      if (!c.is_object()) bad(at, "an object");
      if (!c.contains("name") || !c["name"].is_string()) bad(at + ".name", "a string");
      for (const char* k : {"source", "reason"}) {
        if (c.contains(k) && !c[k].is_string()) bad(at + "." + k, "a string");
      }
    }
  }
  for (const char* k : {"notes", "outputs"}) {
    if (!s.contains(k)) continue;
    for (const auto& e : s[k]) {
      if (!e.is_string()) bad(k, "a list of strings");
    }
  }
}

std::vector<std::string> plotsOf(const json& summary, const fs::path& dir) {
  std::vector<std::string> plots;
  if (summary.contains("outputs")) {
    for (const auto& o : summary["outputs"]) {
      const std::string p = o.get<std::string>();
      // Only plots/<name>: a hand-edited summary cannot link out of the run folder (plots/../..).
      const std::string base = p.rfind("plots/", 0) == 0 ? p.substr(6) : "";
      if (base.empty() || base.find('/') != std::string::npos || base == "." || base == "..") continue;
      if (fs::path(base).extension() != ".png") continue;  // plots/plot_data.json is the charts' data
      if (isFile(dir / p)) plots.push_back(p);
    }
    return plots;
  }
  // An older summary without `outputs`: whatever the plots folder holds.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "plots", ec)) {
    if (e.path().extension() == ".png" && isFile(e.path())) plots.push_back("plots/" + e.path().filename().string());
  }
  std::sort(plots.begin(), plots.end());
  return plots;
}

// plots/plot_data.json, as render/plot_data.h writes it: an object whose "plots" are objects named by
// "file". Its data goes into the page as it is (the page's script reads it defensively); a file that
// is not that is left out and said on the card, the run's page is still written.
constexpr std::size_t kMaxPlotDataBytes = 256 << 20;
constexpr std::size_t kMaxSummaryBytes = 64 << 20;

void readPlotData(RunFolder& r) {
  const fs::path file = r.dir / "plots" / "plot_data.json";
  if (!isFile(file)) return;
  const json::parser_callback_t depth_guard = [](int depth, json::parse_event_t, json&) {
    if (depth > 8) throw std::runtime_error("nested deeper than a plot's data");
    return true;
  };
  try {
    json j = json::parse(core::readBoundedFile(file.string(), kMaxPlotDataBytes), depth_guard);
    if (!j.is_object() || !j.contains("plots") || !j["plots"].is_array()) throw std::runtime_error("no \"plots\" list");
    for (const auto& p : j["plots"]) {
      if (!p.is_object() || !p.contains("file") || !p["file"].is_string()) throw std::runtime_error("a plot without its \"file\"");
    }
    r.plot_data = std::move(j);
  } catch (const std::exception& e) {
    r.plot_data_problem = "plots/plot_data.json is not a robosim plot data file (" + std::string(e.what()) + ")";
  }
}

}  // namespace

std::optional<fs::path> resolveModelFile(const std::string& model, const fs::path& run_dir) {
  if (model.empty()) return std::nullopt;
  const fs::path m(model);
  std::error_code ec;
  if (m.is_absolute()) return fs::is_regular_file(m, ec) ? std::optional<fs::path>(m) : std::nullopt;
  std::vector<fs::path> bases;
  for (fs::path d = fs::absolute(run_dir, ec); !d.empty(); d = d.parent_path()) {
    bases.push_back(d);
    if (d == d.parent_path()) break;
  }
  bases.push_back(fs::current_path(ec));
  bases.push_back(ROBOSIM_SOURCE_DIR);
  for (const auto& b : bases) {
    if (fs::is_regular_file(b / m, ec)) return fs::weakly_canonical(b / m, ec);
  }
  return std::nullopt;
}

std::string displayName(const std::string& folder_name) {
  // A folder's name is bytes: shown as UTF-8, U+FFFD for what is not (the page stays valid text).
  return json::parse(json(folder_name).dump(-1, ' ', false, json::error_handler_t::replace)).get<std::string>();
}

RunFolder readRunFolder(const fs::path& dir) {
  RunFolder r;
  std::error_code ec;
  r.dir = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) r.dir = fs::absolute(dir);
  r.name = displayName(r.dir.filename().string());
  const fs::path file = r.dir / "summary.json";
  std::string text;
  try {
    text = core::readBoundedFile(file.string(), kMaxSummaryBytes);
  } catch (const core::FileReadError& e) {
    throw std::runtime_error(file.string() + ": cannot be read: " + e.what() + " (is this a run's output folder?)");
  }
  // A summary.json nests a few levels (a matrix of values); far deeper is not one of ours, and the
  // page's formatting (recursive) must not meet it.
  constexpr int kMaxDepth = 64;
  const json::parser_callback_t depth_guard = [&](int depth, json::parse_event_t, json&) {
    if (depth > kMaxDepth) {
      throw std::runtime_error(file.string() + ": nested deeper than " + std::to_string(kMaxDepth) +
                               " levels (not a robosim summary)");
    }
    return true;
  };
  try {
    r.summary = json::parse(text, depth_guard);
  } catch (const json::exception& e) {  // a syntax error, and a number out of range ('1e400') too
    throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
  checkSummary(r.summary, file.string());
  r.has_final_png = isFile(r.dir / "final.png");
  r.has_video = isFile(r.dir / "rollout.mp4");
  r.has_log = isFile(r.dir / "log.csv");
  r.plots = plotsOf(r.summary, r.dir);
  readPlotData(r);
  // The file the run loaded (summary.json's model_file, absolute), else the model path looked up.
  const std::string loaded = r.summary.contains("model_file") && r.summary["model_file"].is_string()
                                 ? r.summary["model_file"].get<std::string>() : std::string();
  std::error_code model_ec;
  r.model_file = !loaded.empty() && fs::is_regular_file(loaded, model_ec)
                     ? std::optional<fs::path>(fs::path(loaded))
                     : resolveModelFile(r.summary.value("model", std::string()), r.dir);
  return r;
}

std::vector<RunFolder> readOutFolder(const fs::path& out_root, std::vector<SkippedFolder>* skipped) {
  std::error_code ec;
  if (!fs::is_directory(out_root, ec)) throw std::runtime_error(out_root.string() + ": not a folder");
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(out_root, ec)) {
    const std::string n = e.path().filename().string();
    if (!n.empty() && n[0] != '.' && e.is_directory() && fs::exists(e.path() / "summary.json")) dirs.push_back(e.path());
  }
  if (ec) throw std::runtime_error(out_root.string() + ": cannot be listed (" + ec.message() + ")");
  if (dirs.empty()) throw std::runtime_error(out_root.string() + ": no run folder (*/summary.json) in it");
  std::vector<RunFolder> runs;
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs) {
    try {
      runs.push_back(readRunFolder(d));
    } catch (const std::exception& e) {
      if (!skipped) throw;
      skipped->push_back({displayName(d.filename().string()), e.what()});
    }
  }
  if (runs.empty() && skipped && !skipped->empty()) {
    throw std::runtime_error(out_root.string() + ": no run folder could be read (" + skipped->front().reason + ")");
  }
  std::map<std::string, int> rank;
  std::istringstream order(embedded::kScenarioOrder);
  for (std::string line; std::getline(order, line);) {
    if (!line.empty()) rank.emplace(line, static_cast<int>(rank.size()));
  }
  auto rankOf = [&](const RunFolder& r) {
    const auto it = rank.find(r.summary["scenario"].get<std::string>());
    return it == rank.end() ? static_cast<int>(rank.size()) : it->second;
  };
  std::stable_sort(runs.begin(), runs.end(), [&](const RunFolder& a, const RunFolder& b) {
    const int ra = rankOf(a), rb = rankOf(b);
    return ra != rb ? ra < rb : a.name < b.name;
  });
  return runs;
}

}  // namespace robosim::report
