#include "scenarios/reference/mass_pulley.h"

#include "scenarios/reference/linear_system.h"

namespace robosim::reference::mass_pulley {

LinearLoop pidRigid(const Plant& p, double KP, double KD, double KI, double theta_d) {
  const double m = p.B + p.M;
  LinearLoop L{Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3)};
  // theta'' = (M g0 + KP (theta_d - theta) - KD theta' + KI z) / (B + M)
  L.A << 0, 1, 0,  //
      -KP / m, -KD / m, KI / m,  //
      -1, 0, 0;
  L.b << 0, (p.M * p.g0 + KP * theta_d) / m, theta_d;
  return L;
}

std::vector<double> pidCharacteristic(const Plant& p, double KP, double KD, double KI) {
  return {p.B + p.M, KD, KP, KI};
}

double routhMargin(const Plant& p, double KP, double KD, double KI) { return KP - (p.B + p.M) * KI / KD; }

LinearLoop pdFeedforward(const Plant& p, double KP, double KD, double theta_d, double v) {
  if (p.K <= 0) {
    const double m = p.B + p.M;
    LinearLoop L{Eigen::MatrixXd::Zero(2, 2), Eigen::VectorXd::Zero(2)};
    L.A << 0, 1, -KP / m, -KD / m;
    L.b << 0, (p.M * p.g0 + KP * theta_d + v) / m;
    return L;
  }
  // B theta'' = KP (theta_d - theta) - KD theta' + v - K (theta - q);  M q'' = M g0 - K (q - theta)
  LinearLoop L{Eigen::MatrixXd::Zero(4, 4), Eigen::VectorXd::Zero(4)};
  L.A << 0, 0, 1, 0,  //
      0, 0, 0, 1,  //
      -(KP + p.K) / p.B, p.K / p.B, -KD / p.B, 0,  //
      p.K / p.M, -p.K / p.M, 0, 0;
  L.b << 0, 0, (KP * theta_d + v) / p.B, p.g0;
  return L;
}

std::vector<double> pdCharacteristic(const Plant& p, double KP, double KD) {
  if (p.K <= 0) return {p.B + p.M, KD, KP};
  // (B s^2 + KD s + KP + K)(M s^2 + K) - K^2
  return {p.B * p.M, KD * p.M, p.M * (KP + p.K) + p.B * p.K, KD * p.K, p.K * KP};
}

IlcSequence ilcTrials(const Plant& p, double KP, double KD, double KL, double theta_d, double T,
                      const Eigen::VectorXd& x0, int trials, double v0) {
  IlcSequence s;
  double v = v0;
  for (int i = 0; i < trials; ++i) {
    const LinearLoop L = pdFeedforward(p, KP, KD, theta_d, v);
    const double theta_end = affineResponse(L.A, L.b, x0, T)[0];
    v += KL * (theta_d - theta_end);
    s.theta.push_back(theta_end);
    s.v.push_back(v);
  }
  return s;
}

IlcSequence ilcSteadyStates(const Plant& p, double KP, double KL, double theta_d, int trials, double v0) {
  IlcSequence s;
  double v = v0;
  for (int i = 0; i < trials; ++i) {
    // Equilibrium of either loop: KP (theta_d - theta_i) + v_{i-1} = -M g0.
    const double theta = theta_d + (v + p.M * p.g0) / KP;
    v += KL * (theta_d - theta);
    s.theta.push_back(theta);
    s.v.push_back(v);
  }
  return s;
}

}  // namespace robosim::reference::mass_pulley
