// Files compiled into the library (report/embed.cmake writes them into a generated .cc), so that
// build/tools/report and the scenario binaries work from any directory.
#pragma once

namespace robosim::report::embedded {

extern const char* const kReportTemplate;     // report/templates/report.mustache
extern const char* const kReportCss;          // report/templates/report.css, inlined into the page
extern const char* const kSeedAnswersYaml;    // docs/seed-answers.yaml
extern const char* const kSeedAnswersSource;  // its path in the source tree, for error messages
extern const char* const kScenarioOrder;      // the catalog's scenario names, one a line (the index's order)

}  // namespace robosim::report::embedded
