#include "scenarios/check.h"

#include <cmath>
#include <limits>

namespace robosim::scenarios {

Check Check::near(std::string name, const Eigen::VectorXd& expected, const Eigen::VectorXd& actual, double tol,
                  std::string source) {
  Check c;
  c.name = std::move(name);
  c.expected.assign(expected.data(), expected.data() + expected.size());
  c.actual.assign(actual.data(), actual.data() + actual.size());
  c.tol = tol;
  c.scalar = false;
  c.source = std::move(source);
  c.pass = c.error() <= tol;
  return c;
}

Check Check::near(std::string name, double expected, double actual, double tol, std::string source) {
  Check c = near(std::move(name), Eigen::VectorXd::Constant(1, expected), Eigen::VectorXd::Constant(1, actual), tol,
                 std::move(source));
  c.scalar = true;
  return c;
}

double Check::error() const {
  if (expected.size() != actual.size()) return std::numeric_limits<double>::infinity();
  double e = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    const double d = std::abs(actual[i] - expected[i]);
    if (!(d <= e)) e = d;  // NaN propagates as failure
  }
  return e;
}

nlohmann::json Check::toJson() const {
  nlohmann::json j;
  j["name"] = name;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  if (scalar && expected.size() == 1 && actual.size() == 1) {
    j["expected"] = num(expected[0]);
    j["actual"] = num(actual[0]);
  } else {
    j["expected"] = nlohmann::json::array();
    j["actual"] = nlohmann::json::array();
    for (double v : expected) j["expected"].push_back(num(v));
    for (double v : actual) j["actual"].push_back(num(v));
  }
  j["tol"] = tol;
  j["pass"] = pass;
  j["source"] = source;
  return j;
}

}  // namespace robosim::scenarios
