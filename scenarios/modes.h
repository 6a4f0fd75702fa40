// The modes of a logged signal, identified from the samples alone (Prony's method): a signal
// that solves a linear homogeneous ODE of order n obeys, sampled every h, the recurrence
// y[k+n] = a_1 y[k+n-1] + ... + a_n y[k] with characteristic roots z_i = exp(p_i h); least
// squares gives the a's, their roots the p_i. The loop's gains are not used, only its order.
#pragma once

#include <vector>

#include <Eigen/Dense>

namespace robosim::scenarios {

// Poles p_i [1/s] of y sampled every h_s, for an ODE of the given order. Throws
// std::invalid_argument if there are too few samples.
Eigen::VectorXcd identifyModes(const std::vector<double>& y, double h_s, int order);

// The entries of `identified` reordered to match `expected` (nearest first, each used once).
Eigen::VectorXcd matchRoots(const Eigen::VectorXcd& expected, const Eigen::VectorXcd& identified);

// (re_1, im_1, re_2, im_2, ...) for checks on complex vectors.
Eigen::VectorXd interleaved(const Eigen::VectorXcd& z);

}  // namespace robosim::scenarios
