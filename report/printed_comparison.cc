#include "report/printed_comparison.h"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace robosim::report {
namespace {

void flatten(const nlohmann::json& v, std::vector<const nlohmann::json*>& out, bool& has_object) {
  if (v.is_array()) {
    for (const auto& e : v) flatten(e, out, has_object);
  } else {
    if (v.is_object()) has_object = true;
    out.push_back(&v);
  }
}

std::string show(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

int printedDecimals(const std::string& t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
  int decimals = 0;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i, ++decimals;
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) decimals -= std::atoi(t.c_str() + i + 1);
  return decimals;
}

double roundingTolerance(const std::string& number_text) {
  const int decimals = printedDecimals(number_text);
  // A whole number without a decimal point is the exercise's exact figure (a datum, a count, 0 or 1
  // of a unit vector), not a rounded one: agreement to 1e-6 of it.
  if (decimals == 0 && number_text.find_first_of(".eE") == std::string::npos) {
    return 1e-6 * std::max(1.0, std::fabs(std::strtod(number_text.c_str(), nullptr)));
  }
  return 0.5 * std::pow(10.0, -decimals) * 1.0001 + 1e-12;
}

Comparison comparePrinted(const nlohmann::json& value, const PrintedAnswer& printed) {
  std::vector<const nlohmann::json*> v;
  bool has_object = false;
  flatten(value, v, has_object);
  if (has_object) return {Agreement::kNotComparable, "the value is a structure, not a list of numbers"};
  const auto& p = printed.components;
  if (v.size() != p.size()) {
    return {Agreement::kDiffers, std::to_string(v.size()) + " components against " + std::to_string(p.size()) + " printed"};
  }
  double worst_excess = -INFINITY, worst_diff = 0, worst_tol = 0;
  int worst_decimals = 0;
  bool numeric = false;
  int compared = 0;
  const std::string allowance = printed.tol ? "the stated tol" : "";
  for (std::size_t i = 0; i < v.size(); ++i) {
    const nlohmann::json& x = *v[i];
    if (p[i].missing) continue;  // not printed: nothing to compare
    ++compared;
    if (x.is_number() && p[i].is_number) {
      numeric = true;
      const double diff = std::fabs(x.get<double>() - p[i].value);
      const double tol = printed.tol ? *printed.tol : roundingTolerance(p[i].text);
      // NaN differs: !(diff <= tol).
      if (!(diff <= tol)) {
        return {Agreement::kDiffers, "component " + std::to_string(i + 1) + ": |v - p| = " + show(diff) +
                                         ", more than the " + show(tol) + " " +
                                         (printed.tol ? allowance : "its " + std::to_string(printedDecimals(p[i].text)) +
                                                                        " printed decimals") + " allow"};
      }
      if (diff - tol > worst_excess) {
        worst_excess = diff - tol;
        worst_diff = diff;
        worst_tol = tol;
        worst_decimals = printedDecimals(p[i].text);
      }
    } else if (x.is_number() || p[i].is_number || x.is_null()) {
      return {Agreement::kNotComparable, "component " + std::to_string(i + 1) + " is printed as '" + p[i].text + "'"};
    } else {
      const std::string s = x.is_string() ? x.get<std::string>() : x.dump();  // bools: true / false
      if (s != p[i].text) {
        return {Agreement::kDiffers, "component " + std::to_string(i + 1) + ": '" + s + "' against '" + p[i].text + "'"};
      }
    }
  }
  if (compared == 0) return {Agreement::kNotComparable, "no component is printed"};
  if (!numeric) return {Agreement::kAgree, "the same text"};
  return {Agreement::kAgree, "largest |v - p| = " + show(worst_diff) + ", within the " + show(worst_tol) + " of " +
                                 (printed.tol ? allowance : std::to_string(worst_decimals) + " printed decimals")};
}

}  // namespace robosim::report
