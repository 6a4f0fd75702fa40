// The catalog's scenario names, for tests parameterized over every scenario.
#pragma once

#include <string>
#include <vector>

#include "scenarios/catalog.h"

namespace robosim::test {

inline std::vector<std::string> scenarioNames() {
  std::vector<std::string> n;
  for (const auto& e : scenarios::scenarioCatalog()) n.push_back(e.name);
  return n;
}

}  // namespace robosim::test
