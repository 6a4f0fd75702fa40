#include "controllers/registry.h"

#include <cmath>
#include <stdexcept>

#include "controllers/task_frame_fl.h"

namespace robosim::controllers {

namespace {

const std::vector<double>& require(const ControllerConfig& c, const std::string& key) {
  auto it = c.values.find(key);
  if (it == c.values.end()) throw std::invalid_argument("controller config lacks '" + key + "'");
  return it->second;
}

Eigen::VectorXd vec(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()); }

std::unique_ptr<Controller> makeTaskFrameFL(const ControllerConfig& c) {
  TaskFrameFLParams p;
  for (double a : require(c, "task_axes")) p.task_axes.push_back(static_cast<int>(a));
  const auto& R = require(c, "R");  // row-major m x m
  const int m = static_cast<int>(std::lround(std::sqrt(static_cast<double>(R.size()))));
  if (m * m != static_cast<int>(R.size())) throw std::invalid_argument("task_frame_fl: R must have m*m entries");
  p.R.resize(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) p.R(i, j) = R[i * m + j];
  p.kp = vec(require(c, "kp"));
  p.kd = vec(require(c, "kd"));
  p.reference = c.reference;
  return std::make_unique<TaskFrameFL>(std::move(p));
}

ControllerConfig exampleTaskFrameFL() {
  ControllerConfig c;
  c.values["task_axes"] = {0, 1};
  c.values["R"] = {0.6, -0.8, 0.8, 0.6};
  c.values["kp"] = {4, 16};
  c.values["kd"] = {4, 8};
  Eigen::Vector2d Pi(2, 1), Pf(1, 2.5);
  auto law = std::make_shared<sim::Quintic>((Pf - Pi).norm(), 1.0);
  c.reference = std::make_shared<sim::LinearPath>(Pi, Pf, law);
  return c;
}

}  // namespace

const std::vector<ControllerEntry>& controllerRegistry() {
  static const std::vector<ControllerEntry> entries = {
      {"task_frame_fl", "task-frame feedback linearization with decoupled task-frame PD (seed 000 ex2)",
       makeTaskFrameFL, exampleTaskFrameFL, "models/rp_planar.xml", "ee"},
  };
  return entries;
}

std::unique_ptr<Controller> makeController(const std::string& name, const ControllerConfig& config) {
  std::string names;
  for (const auto& e : controllerRegistry()) {
    if (e.name == name) return e.make(config);
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown controller '" + name + "' (registered: " + names + ")");
}

}  // namespace robosim::controllers
