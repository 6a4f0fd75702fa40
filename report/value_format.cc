#include "report/value_format.h"

#include <cmath>
#include <cstdio>

namespace robosim::report {

std::string formatNumber(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return "0";  // also -0
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string formatInline(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string:
      return v.get<std::string>();
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return v.dump();
    case nlohmann::json::value_t::number_float:
      return formatNumber(v.get<double>());
    case nlohmann::json::value_t::array: {
      std::string s = "(";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatInline(v[i]);
      return s + ")";
    }
    case nlohmann::json::value_t::object: {
      std::string s;
      for (auto it = v.begin(); it != v.end(); ++it) s += (s.empty() ? "" : ", ") + it.key() + " = " + formatInline(*it);
      return s;
    }
    default:
      return v.dump();
  }
}

std::vector<std::string> formatLines(const nlohmann::json& v) {
  bool nested = false;
  if (v.is_array()) {
    for (const auto& e : v) nested = nested || e.is_array() || e.is_object();
  }
  if (!nested) return {formatInline(v)};
  std::vector<std::string> lines;
  for (const auto& e : v) lines.push_back(formatInline(e));
  return lines;
}

}  // namespace robosim::report
