// A named comparison of a simulated (or recomputed) figure against an independently derived
// expectation, and the report of a run: its named values and its checks (passed, failed or
// skipped with the reason).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <functional>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace robosim::scenarios {

class Run;

struct Check {
  enum class Status { kPass, kFail, kSkipped };
  std::string name;
  std::vector<double> expected, actual;
  double tol = 0;      // absolute: pass iff max_i |actual_i - expected_i| <= tol
  Status status = Status::kFail;
  bool scalar = true;  // written as a number rather than a list
  std::string source;  // where `expected` comes from (and how tol was set)
  std::string reason;  // why it was skipped
  // Skipped only: the default settings evaluate it, so --check treats the skip as a failure.
  bool required = true;

  static Check near(std::string name, const Eigen::VectorXd& expected, const Eigen::VectorXd& actual, double tol,
                    std::string source);
  static Check near(std::string name, double expected, double actual, double tol, std::string source);
  static Check skipped(std::string name, std::string reason, bool required);
  double error() const;  // max_i |actual_i - expected_i| (inf if sizes differ, NaN fails)
  bool passed() const { return status == Status::kPass; }
  bool skippedCheck() const { return status == Status::kSkipped; }
  nlohmann::json toJson() const;
};

class Report {
 public:
  // A named figure of the exercise (SCENARIOS.md) under summary.json "values".
  void value(const std::string& key, nlohmann::json v) { values_[key] = std::move(v); }
  void value(const std::string& key, const Eigen::VectorXd& v);
  template <class Derived>
  void value(const std::string& key, const Eigen::MatrixBase<Derived>& v) {
    value(key, Eigen::VectorXd(v));
  }
  void value(const std::string& key, double v) { values_[key] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
  void value(const std::string& key, bool v) { values_[key] = v; }
  void value(const std::string& key, int v) { values_[key] = v; }
  void check(Check c) { checks_.push_back(std::move(c)); }
  void check(std::string name, double expected, double actual, double tol, std::string source) {
    check(Check::near(std::move(name), expected, actual, tol, std::move(source)));
  }
  void check(std::string name, const Eigen::VectorXd& expected, const Eigen::VectorXd& actual, double tol,
             std::string source) {
    check(Check::near(std::move(name), expected, actual, tol, std::move(source)));
  }
  // A quantity of the run against its exact value: actual = quantity(run), and the tolerance
  // exact_tol widened by the measured discretization error where the run is not exact
  // (Run::tolerance); the source says which.
  // scale: for a quantity expected to be 0, the size it is small against (1 for a relative
  // deviation, the peak of an error for that error's deviation): the widening is capped at 5 % of it.
  void compare(const Run& run, std::string name, const Eigen::VectorXd& expected,
               const std::function<Eigen::VectorXd(const Run&)>& quantity, double exact_tol, const std::string& source,
               double scale = 0);
  // A claim of a kinematic closed loop, exact when joint velocities are realized ideally: as
  // compare(), but under velocity=servo not applicable (the inner loop's lag of about 1/Kv is in no
  // closed form), with the measured deviation in the reason.
  void compareIdealVelocity(const Run& run, std::string name, const Eigen::VectorXd& expected,
                            const std::function<Eigen::VectorXd(const Run&)>& quantity, double exact_tol,
                            const std::string& source, double scale = 0);
  // This run cannot evaluate the check (too short, no matched start) though the defaults do:
  // listed as skipped, and --check fails.
  void skip(std::string name, std::string reason) { checks_.push_back(Check::skipped(std::move(name), std::move(reason), true)); }
  // The check does not apply to the variant chosen by a parameter (a quintic law has no ramp):
  // listed as skipped, not counted against --check.
  void notApplicable(std::string name, std::string reason) {
    checks_.push_back(Check::skipped(std::move(name), std::move(reason), false));
  }

  // Something a user should know about the run that no check expresses (a joint limit reached, a
  // cable that would have gone slack): summary.json "notes", printed by the binary.
  void note(std::string text) { notes_.push_back(std::move(text)); }
  const std::vector<std::string>& notes() const { return notes_; }

  const nlohmann::json& values() const { return values_; }
  const std::vector<Check>& checks() const { return checks_; }
  int passed() const;
  int failed() const;
  int skipped() const;
  int requiredSkipped() const;

 private:
  int count(const std::function<bool(const Check&)>& which) const;
  nlohmann::json values_ = nlohmann::json::object();
  std::vector<Check> checks_;
  std::vector<std::string> notes_;
};

}  // namespace robosim::scenarios
