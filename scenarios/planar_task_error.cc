#include "scenarios/planar_task_error.h"

#include <algorithm>

namespace robosim::scenarios {

Eigen::Vector2d taskError(const Row& row, const PlanarTask& task) {
  const Eigen::Vector2d p(row[task.point + "_" + task.axes[0]], row[task.point + "_" + task.axes[1]]);
  return task.R(row.t()).transpose() * (task.pd(row.t()) - p);
}

std::vector<double> taskErrorSeries(const Run& run, const PlanarTask& task, int axis) {
  const auto t = run.series("t"), x = run.series(task.point + "_" + task.axes[0]),
             y = run.series(task.point + "_" + task.axes[1]);
  std::vector<double> e(t.size());
  for (size_t k = 0; k < t.size(); ++k) e[k] = (task.R(t[k]).transpose() * (task.pd(t[k]) - Eigen::Vector2d(x[k], y[k])))[axis];
  return e;
}

double maxTaskErrorDeviation(const Run& run, int trial, const PlanarTask& task,
                             const std::function<Eigen::Vector2d(double)>& expected) {
  const auto [b, e] = run.rowsOf(trial);
  double dev = 0;
  for (size_t k = b; k < e; ++k) {
    const Row row(run.log(), k);
    dev = std::max(dev, (taskError(row, task) - expected(row.t())).cwiseAbs().maxCoeff());
  }
  return dev;
}

std::vector<double> trackingErrors(const Run& run, int trial, const PlanarTask& task) {
  const auto [b, e] = run.rowsOf(trial);
  std::vector<double> err;
  err.reserve(e - b);
  for (size_t k = b; k < e; ++k) err.push_back(taskError(Row(run.log(), k), task).norm());
  return err;
}

double maxTrackingError(const Run& run, int trial, const PlanarTask& task) {
  const std::vector<double> err = trackingErrors(run, trial, task);
  return err.empty() ? 0.0 : *std::max_element(err.begin(), err.end());
}

}  // namespace robosim::scenarios
