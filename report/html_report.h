// The HTML pages of runs: one run's DIR/report.html and out/index.html of every run beside it.
// Static and offline: one file each (style inlined, no script or font from elsewhere), opening
// from file://; images, plots and the video are linked relative to the page.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/run_folder.h"
#include "report/seed_answers.h"

namespace robosim::report {

// The page for pageData()'s data, through the embedded report/templates/report.mustache.
// Throws std::runtime_error if the template does not parse.
std::string renderPage(const nlohmann::json& page_data);

// RUN_DIR/report.html from RUN_DIR/summary.json and the files beside it.
// Throws std::runtime_error naming the file and the reason.
void writeScenarioReport(const std::filesystem::path& run_dir);
void writeScenarioReport(const std::filesystem::path& run_dir, const SeedAnswers& answers);
// The same, the page as it reads once RUN_DIR is renamed to committed_dir: named after it (title,
// card, anchors) and linking from there (the model file). A run writes its page in a staging folder
// (app/output_transaction.h) whose files then move to its output folder.
void writeScenarioReport(const std::filesystem::path& run_dir, const SeedAnswers& answers,
                         const std::filesystem::path& committed_dir);

// OUT_ROOT/index.html from every OUT_ROOT/*/summary.json. Throws std::runtime_error naming the
// file and the reason (OUT_ROOT without any run included).
// Returns the run folders left out (their summary.json unreadable), which the page names at its top.
std::vector<SkippedFolder> writeIndex(const std::filesystem::path& out_root);
std::vector<SkippedFolder> writeIndex(const std::filesystem::path& out_root, const SeedAnswers& answers);

}  // namespace robosim::report
