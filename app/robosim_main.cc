// main() of robosim, the one binary of every scenario. Called by a scenario's name (the link
// build/scenarios/<name> -> ../robosim) it runs that scenario; `robosim NAME [options]` does the
// same; `robosim --list` prints the catalog's names, one per line.
#include <cstring>
#include <iostream>
#include <string>

#include "app/cli.h"
#include "scenarios/catalog.h"

namespace {

std::string baseName(const char* path) {
  const char* slash = std::strrchr(path, '/');
  return slash ? slash + 1 : path;
}

void usage(std::ostream& os) {
  os << "usage: robosim NAME [options]   (or build/scenarios/NAME [options]; NAME --help for the options)\n"
        "       robosim --list           the scenarios, one per line\n"
        "scenarios:";
  for (const auto& e : robosim::scenarios::scenarioCatalog()) os << " " << e.name;
  os << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::string self = argc > 0 ? baseName(argv[0]) : "robosim";
  if (self != "robosim") return robosim::app::runScenarioCli(self, argc, argv);
  if (argc < 2) {
    usage(std::cerr);
    return robosim::app::kExitBadInput;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h") {
    usage(std::cout);
    return robosim::app::kExitOk;
  }
  if (first == "--list") {
    for (const auto& e : robosim::scenarios::scenarioCatalog()) std::cout << e.name << "\n";
    return robosim::app::kExitOk;
  }
  return robosim::app::runScenarioCli(first, argc - 1, argv + 1);
}
