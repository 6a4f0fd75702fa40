// Closed loops of the mass-pulley system of seed 000 ex. 3, derived by hand (independent of
// MuJoCo). theta [m]: position of the driven mass B (+ towards the pulley); q [m]: position of the
// hanging mass M (+ down, q = theta when the elastic cable is unstretched).
//   rigid cable:    (B + M) theta'' - M g0 = F
//   elastic cable:  B theta'' + K (theta - q) = F,   M q'' + K (q - theta) - M g0 = 0
// Each loop is linear, x' = A x + b, so its response is affineResponse(A, b, x0, t).
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace robosim::reference::mass_pulley {

struct Plant {
  double B = 2, M = 1, g0 = 9.81;  // [kg], [kg], [m/s^2]
  double K = 0;                    // cable stiffness [N/m]; 0 = rigid
};

struct LinearLoop {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

// PID F = KP (theta_d - theta) - KD theta' + KI z, z' = theta_d - theta, rigid cable.
// State (theta, theta', z).
LinearLoop pidRigid(const Plant& p, double KP, double KD, double KI, double theta_d);
// (B + M) s^3 + KD s^2 + KP s + KI, highest power first.
std::vector<double> pidCharacteristic(const Plant& p, double KP, double KD, double KI);
// First-column entry of the Routh table that can change sign: KP - (B + M) KI / KD.
double routhMargin(const Plant& p, double KP, double KD, double KI);

// PD with constant feedforward F = KP (theta_d - theta) - KD theta' + v.
// Rigid: state (theta, theta'); elastic: state (theta, q, theta', q').
LinearLoop pdFeedforward(const Plant& p, double KP, double KD, double theta_d, double v);
// Rigid: (B + M) s^2 + KD s + KP. Elastic: (B s^2 + KD s + KP + K)(M s^2 + K) - K^2.
std::vector<double> pdCharacteristic(const Plant& p, double KP, double KD);

// The iterative feedforward over trials of length T_s, each starting from x0 (the loop's state):
// trial i runs with v_{i-1} (v_0 = v0), ends at theta_i, and v_i = v_{i-1} + KL (theta_d - theta_i).
struct IlcSequence {
  std::vector<double> theta;  // theta_i, i = 1..N
  std::vector<double> v;      // v_i, i = 1..N
};
IlcSequence ilcTrials(const Plant& p, double KP, double KD, double KL, double theta_d, double T_s,
                      const Eigen::VectorXd& x0, int trials, double v0 = 0);
// The same when every trial reaches its steady state: theta_i = theta_d + (v_{i-1} + M g0) / KP
// (for either cable), the idealization of the seed's argument.
IlcSequence ilcSteadyStates(const Plant& p, double KP, double KL, double theta_d, int trials, double v0 = 0);

}  // namespace robosim::reference::mass_pulley
