#include "report/html_report.h"

#include <stdexcept>

#include <kainjow/mustache.hpp>

#include "report/atomic_file.h"
#include "report/embedded_files.h"
#include "report/mustache_data.h"
#include "report/page_data.h"
#include "report/run_folder.h"

namespace robosim::report {

std::string renderPage(const nlohmann::json& page_data) {
  kainjow::mustache::mustache tmpl(embedded::kReportTemplate);
  if (!tmpl.is_valid()) throw std::runtime_error("report/templates/report.mustache: " + tmpl.error_message());
  nlohmann::json data = page_data;
  data["css"] = embedded::kReportCss;  // inlined: the page is one self-contained file
  // The interactive plots: uPlot and our script, inlined too (nothing is fetched).
  const bool interactive = *embedded::kUplotJs != '\0';
  data["interactive"] = interactive;
  data["uplot_js"] = embedded::kUplotJs;
  data["uplot_css"] = embedded::kUplotCss;
  data["plots_js"] = embedded::kPlotsJs;
  return tmpl.render(toMustache(data));
}

void writeScenarioReport(const std::filesystem::path& run_dir) { writeScenarioReport(run_dir, embeddedSeedAnswers()); }

void writeScenarioReport(const std::filesystem::path& run_dir, const SeedAnswers& answers) {
  const RunFolder run = readRunFolder(run_dir);
  writeFileAtomically(run.dir / "report.html", renderPage(pageData({run}, answers, run.dir, true)));
}

void writeScenarioReport(const std::filesystem::path& run_dir, const SeedAnswers& answers,
                         const std::filesystem::path& committed_dir) {
  RunFolder run = readRunFolder(run_dir);
  const std::filesystem::path staged = run.dir;
  run.dir = std::filesystem::absolute(committed_dir).lexically_normal();
  if (!run.dir.has_filename()) run.dir = run.dir.parent_path();
  run.name = displayName(run.dir.filename().string());
  writeFileAtomically(staged / "report.html", renderPage(pageData({run}, answers, run.dir, true)));
}

std::vector<SkippedFolder> writeIndex(const std::filesystem::path& out_root) { return writeIndex(out_root, embeddedSeedAnswers()); }

std::vector<SkippedFolder> writeIndex(const std::filesystem::path& out_root, const SeedAnswers& answers) {
  std::vector<SkippedFolder> skipped;
  const auto runs = readOutFolder(out_root, &skipped);
  nlohmann::json page = pageData(runs, answers, out_root, false);
  page["has_skipped_folders"] = !skipped.empty();
  page["skipped_folders"] = nlohmann::json::array();
  for (const auto& f : skipped) page["skipped_folders"].push_back({{"name", f.name}, {"reason", f.reason}});
  writeFileAtomically(out_root / "index.html", renderPage(page));
  return skipped;
}

}  // namespace robosim::report
