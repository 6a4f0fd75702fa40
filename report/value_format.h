// summary.json values as a reader sees them: numbers to 6 significant digits, lists in parentheses.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace robosim::report {

// 6 significant digits, -0 as 0: 629.8500000000001 -> "629.85", 1.4689804928e-11 -> "1.46898e-11".
std::string formatNumber(double x);

// On one line: 3 -> "3", [1, 2] -> "(1, 2)", {"a": 1} -> "a = 1", true -> "true", a string as is.
std::string formatInline(const nlohmann::json& v);

// One line per element where a list holds lists or objects (a DH table: one row per joint), one
// line otherwise.
std::vector<std::string> formatLines(const nlohmann::json& v);

}  // namespace robosim::report
