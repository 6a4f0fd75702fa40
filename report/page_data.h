// The data of a report page, built from the runs' summary.json files and the seed answers: what
// report/templates/report.mustache shows, as JSON (every text still unescaped; the template
// escapes it).
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/run_folder.h"
#include "report/seed_answers.h"

namespace robosim::report {

// html_dir: the folder the page is written into; every link is relative to it (final.png in a
// run's own report.html, NAME/final.png in out/index.html). single: one run's report.html.
nlohmann::json pageData(const std::vector<RunFolder>& runs, const SeedAnswers& answers,
                        const std::filesystem::path& html_dir, bool single);

}  // namespace robosim::report
