// report: the HTML report of runs, from their output folders alone.
//   build/tools/report OUT_DIR           OUT_DIR/index.html from every OUT_DIR/*/summary.json
// Exit codes: 0 written; 1 written, but run folders whose summary.json cannot be read were left out
// (each named on stderr and at the page's top); 2 usage, or nothing that could be shown.
//   build/tools/report --single RUN_DIR  RUN_DIR/report.html for one run
// --answers FILE replaces the seed answers compiled in (to try an edited table): one document, the
// form of docs/seed-answers.yaml followed by scenarios: <name>: with each exercise's answers.
#include <cstdio>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "report/html_report.h"
#include "report/seed_answers.h"

int main(int argc, char** argv) {
  CLI::App app{"Writes the HTML report of runs: OUT_DIR/index.html for every run folder in OUT_DIR,\n"
               "or RUN_DIR/report.html with --single. The pages are static and open from file://."};
  std::string dir, answers_file;
  bool single = false;
  app.add_option("DIR", dir, "the out/ folder (or, with --single, one run's folder)")->required();
  app.add_flag("--single", single, "write DIR/report.html for the one run in DIR");
  app.add_option("--answers", answers_file, "seed answers as one YAML document: docs/seed-answers.yaml, then "
                 "scenarios: NAME: each exercise's seed_answers.yaml (default: those files as built)")
      ->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors are bad input, exit 2, like the scenario binaries'.
    std::fprintf(stderr, "report: %s\nRun with --help for usage.\n", e.what());
    return 2;
  }
  try {
    const robosim::report::SeedAnswers answers = answers_file.empty()
                                                     ? robosim::report::embeddedSeedAnswers()
                                                     : robosim::report::loadSeedAnswers(answers_file);
    std::vector<robosim::report::SkippedFolder> skipped;
    if (single) {
      robosim::report::writeScenarioReport(dir, answers);
    } else {
      skipped = robosim::report::writeIndex(dir, answers);
    }
    const auto page = std::filesystem::path(dir) / (single ? "report.html" : "index.html");
    std::printf("%s\n", page.lexically_normal().c_str());
    // The page is written without them; each is named here and at the page's top.
    for (const auto& f : skipped) std::fprintf(stderr, "report: left out %s: %s\n", f.name.c_str(), f.reason.c_str());
    if (!skipped.empty()) return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report: %s\n", e.what());
    return 2;
  }
  return 0;
}
