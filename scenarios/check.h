// A named comparison of a simulated (or recomputed) figure against an independently
// derived expectation, written to summary.json.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace robosim::scenarios {

struct Check {
  std::string name;
  std::vector<double> expected, actual;
  double tol = 0;      // absolute: pass iff max_i |actual_i - expected_i| <= tol
  bool pass = false;
  bool scalar = true;  // written as a number rather than a list
  std::string source;  // where `expected` comes from

  static Check near(std::string name, const Eigen::VectorXd& expected, const Eigen::VectorXd& actual, double tol,
                    std::string source);
  static Check near(std::string name, double expected, double actual, double tol, std::string source);
  double error() const;  // max_i |actual_i - expected_i| (inf if sizes differ)
  nlohmann::json toJson() const;
};

}  // namespace robosim::scenarios
