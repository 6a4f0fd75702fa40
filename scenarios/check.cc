#include "scenarios/check.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "scenarios/run.h"

namespace robosim::scenarios {

namespace {
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
}  // namespace

Check Check::near(std::string name, const Eigen::VectorXd& expected, const Eigen::VectorXd& actual, double tol,
                  std::string source) {
  Check c;
  c.name = std::move(name);
  c.expected.assign(expected.data(), expected.data() + expected.size());
  c.actual.assign(actual.data(), actual.data() + actual.size());
  c.tol = tol;
  c.scalar = false;
  c.source = std::move(source);
  c.status = c.error() <= tol ? Status::kPass : Status::kFail;
  return c;
}

Check Check::near(std::string name, double expected, double actual, double tol, std::string source) {
  Check c = near(std::move(name), Eigen::VectorXd::Constant(1, expected), Eigen::VectorXd::Constant(1, actual), tol,
                 std::move(source));
  c.scalar = true;
  return c;
}

Check Check::skipped(std::string name, std::string reason, bool required) {
  Check c;
  c.name = std::move(name);
  c.status = Status::kSkipped;
  c.reason = std::move(reason);
  c.required = required;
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
  if (status == Status::kSkipped) {
    j["expected"] = nullptr;
    j["actual"] = nullptr;
    j["tol"] = nullptr;
    j["pass"] = nullptr;
    j["skipped"] = true;
    j["reason"] = reason;
    j["required"] = required;
    j["source"] = source;
    return j;
  }
  if (scalar && expected.size() == 1 && actual.size() == 1) {
    j["expected"] = num(expected[0]);
    j["actual"] = num(actual[0]);
  } else {
    j["expected"] = nlohmann::json::array();
    j["actual"] = nlohmann::json::array();
    for (double v : expected) j["expected"].push_back(num(v));
    for (double v : actual) j["actual"].push_back(num(v));
  }
  j["error"] = num(error());
  j["tol"] = tol;
  j["pass"] = status == Status::kPass;
  j["skipped"] = false;
  j["source"] = source;
  return j;
}

void Report::value(const std::string& key, const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(num(v[i]));
  values_[key] = a;
}

void Report::compare(const Run& run, std::string name, const Eigen::VectorXd& expected,
                     const std::function<Eigen::VectorXd(const Run&)>& quantity, double exact_tol,
                     const std::string& source, double scale) {
  Run::Tolerance tol = run.tolerance(quantity, exact_tol);
  // A discretization allowance beyond 5 % of the expected value (or of the given scale, for a
  // quantity expected to be 0) would let a coarse run pass with a different result: the allowance
  // is capped there (refine dt to pass).
  const double s = std::max(expected.size() ? expected.lpNorm<Eigen::Infinity>() : 0.0, scale);
  if (s > 0 && tol.tol > exact_tol + 0.05 * s) {
    tol.tol = exact_tol + 0.05 * s;
    tol.how += std::string(" (capped at 5 % of ") + (scale > 0 ? "the quantity's scale" : "|expected|") +
               ": a finer dt is needed for a larger allowance)";
  }
  Check c = Check::near(std::move(name), expected, quantity(run), tol.tol, source + "; " + tol.how);
  c.scalar = expected.size() == 1;
  check(std::move(c));
}

void Report::compareIdealVelocity(const Run& run, std::string name, const Eigen::VectorXd& expected,
                                  const std::function<Eigen::VectorXd(const Run&)>& quantity, double exact_tol,
                                  const std::string& source, double scale) {
  if (run.settings().velocity == sim::VelocityRealization::kIdeal) {
    compare(run, std::move(name), expected, quantity, exact_tol, source, scale);
    return;
  }
  char dev[64];
  std::snprintf(dev, sizeof(dev), "%.3g", (quantity(run) - expected).cwiseAbs().maxCoeff());
  notApplicable(std::move(name), std::string("velocity=servo: the closed form (") + source +
                                     ") assumes ideally realized joint velocities; measured deviation " + dev);
}

int Report::count(const std::function<bool(const Check&)>& which) const {
  int n = 0;
  for (const auto& c : checks_) n += which(c);
  return n;
}
int Report::passed() const { return count([](const Check& c) { return c.status == Check::Status::kPass; }); }
int Report::failed() const { return count([](const Check& c) { return c.status == Check::Status::kFail; }); }
int Report::skipped() const { return count([](const Check& c) { return c.status == Check::Status::kSkipped; }); }
int Report::requiredSkipped() const {
  return count([](const Check& c) { return c.status == Check::Status::kSkipped && c.required; });
}

}  // namespace robosim::scenarios
