// Files compiled into the library (report/embed.cmake writes them into a generated .cc), so that
// build/tools/report and the scenario binaries work from any directory.
#pragma once

namespace robosim::report::embedded {

extern const char* const kReportTemplate;     // report/templates/report.mustache
extern const char* const kReportCss;          // report/templates/report.css, inlined into the page
extern const char* const kPlotsJs;           // report/templates/plots.js: the interactive plots
extern const char* const kUplotJs;           // uPlot (report/web, npm), inlined; "" when not installed
extern const char* const kUplotCss;
extern const char* const kSeedAnswersYaml;    // docs/seed-answers.yaml: the seeds and the errata
extern const char* const kSeedAnswersSource;  // its path in the source tree, for error messages
// Each exercise's printed answers, scenarios/<name>/seed_answers.yaml, in the catalog's order (an
// exercise without that file is not listed).
extern const char* const kScenarioAnswersNames[];
extern const char* const kScenarioAnswersYaml[];
extern const int kScenarioAnswersCount;
extern const char* const kScenarioOrder;      // the catalog's scenario names, one a line (the index's order)

}  // namespace robosim::report::embedded
