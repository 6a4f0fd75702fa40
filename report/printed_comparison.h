// A simulated value against the seed's printed answer, judged to the decimals the seed prints.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "report/seed_answers.h"

namespace robosim::report {

enum class Agreement {
  kAgree,          // every component rounds to what is printed
  kDiffers,        // a component does not, or the sizes differ
  kNotComparable,  // printed as text where the value is a number (or the value is an object)
};

struct Comparison {
  Agreement agreement = Agreement::kNotComparable;
  std::string detail;  // for a tooltip: "max |v - p| = 0.05, allowed 0.05 (1 decimal printed)"
};

// Decimals a number is printed with, from its text: "629.8" -> 1, "-244.80" -> 2, "5" -> 0,
// "1.5e-3" -> 4, "3e2" -> -2.
int printedDecimals(const std::string& number_text);

// Half a unit of the last printed decimal (with 1e-4 relative slack for the printer's own
// rounding and 1e-12 absolute for zeros): |v - p| <= 0.5 * 10^-d * 1.0001 + 1e-12. A whole number
// printed without a decimal point ("9", "0", "1") is exact: 1e-6 x max(1, |p|).
double roundingTolerance(const std::string& number_text);

// value: a summary.json value (number, bool, string or nested list of them), flattened in order.
Comparison comparePrinted(const nlohmann::json& value, const PrintedAnswer& printed);

}  // namespace robosim::report
