// What a controller sees at one evaluation: the measured state and sensors of the plant, and
// the terms of its own (controller) model at that state, all at the integrator stage being
// evaluated.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/model_terms.h"

namespace robosim::core {

// What a controller asks the simulation to provide; fixed by its parameters.
struct ObservationRequest {
  std::vector<std::string> frames;   // sites or bodies of the controller model: Observation::model->frame(i)
  std::vector<std::string> sensors;  // sensors of the plant, by name: Observation::sensors[i]
  bool coriolis_products = false;    // needs ModelTerms::coriolisTimes()
};

struct Observation {
  double t = 0;        // time within the trial [s]
  int trial = 0;       // 0-based trial index
  Eigen::VectorXd q;   // (nq) joint positions of the plant
  // (nv) joint velocities of the plant. For joint-velocity commands realized ideally (the plant
  // follows the command exactly, so it has no velocity state of its own) this is the velocity
  // with which the plant reached the stage being evaluated.
  Eigen::VectorXd qd;
  // Readings of the requested plant sensors, in request order. Position- and velocity-stage
  // sensors are computed at the stage being evaluated; acceleration-stage sensors (force,
  // torque, accelerometer) depend on the command and hold the previous stage's value.
  std::vector<Eigen::VectorXd> sensors;
  const ModelTerms* model = nullptr;  // controller-model terms at (q, qd), with the requested frames
  // (Controller::memory().size()) the controller's declared memory of the earlier trials, held by
  // the simulation; null outside one.
  const Eigen::VectorXd* memory = nullptr;
};

}  // namespace robosim::core
