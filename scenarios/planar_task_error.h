// The task-frame error of a planar tracking exercise measured on the plant: e_R = R(t)^T (p_d(t) -
// p), p the traced end-effector site of the log, p_d and R the exercise's own closed forms (not the
// controller's signals), and its largest deviation from a closed-form error history.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "scenarios/run.h"

namespace robosim::scenarios {

struct PlanarTask {
  std::string point;                                // traced site, logged as <point>_<axis>
  std::function<Eigen::Vector2d(double t_s)> pd;    // desired position [m]
  std::function<Eigen::Matrix2d(double t_s)> R;     // task frame, columns = task axes
  std::array<char, 2> axes{'x', 'y'};               // the world axes of the plane (x, z: a vertical one)
};

Eigen::Vector2d taskError(const Row& row, const PlanarTask& task);
// Component `axis` of e_R at every logged row (a derived column's values).
std::vector<double> taskErrorSeries(const Run& run, const PlanarTask& task, int axis);
// max over the trial's rows of max_i |e_R,i(t) - expected_i(t)| [m]
double maxTaskErrorDeviation(const Run& run, int trial, const PlanarTask& task,
                             const std::function<Eigen::Vector2d(double t_s)>& expected);
// |p_d - p| [m] at every row of the trial
std::vector<double> trackingErrors(const Run& run, int trial, const PlanarTask& task);
// max over the trial's rows of |p_d - p| [m]
double maxTrackingError(const Run& run, int trial, const PlanarTask& task);

}  // namespace robosim::scenarios
