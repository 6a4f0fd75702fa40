// What the sweep tests read of a sweep.csv: its rows as cells, without the wall_s column (the one
// thing that may differ between two sweeps of the same runs).
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "sweep/sweep_table.h"

namespace robosim::test {

inline std::vector<std::vector<std::string>> sweepTableWithoutTiming(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  long wall = -1;
  while (std::getline(in, line)) {
    auto cells = sweep::parseCsvLine(line);
    if (rows.empty()) {
      for (size_t i = 0; i < cells.size(); ++i) {
        if (cells[i] == "wall_s") wall = static_cast<long>(i);
      }
    }
    if (wall >= 0 && wall < static_cast<long>(cells.size())) cells.erase(cells.begin() + wall);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace robosim::test
