#include "scenarios/reference/dh_lagrangian.h"

#include <cmath>

#include <unsupported/Eigen/AutoDiff>

namespace robosim::reference {

namespace {

using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

template <class S>
Eigen::Matrix<S, 4, 4> dh(double alpha, double a, double d, const S& theta) {
  using std::cos;
  using std::sin;
  const S ct = cos(theta), st = sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix<S, 4, 4> A;
  A << ct, -st * ca, st * sa, a * ct,
       st, ct * ca, -ct * sa, a * st,
       S(0), S(sa), S(ca), S(d),
       S(0), S(0), S(0), S(1);
  return A;
}

// M(q) and U(q) for a scalar type S (double, or AutoDiff to get their derivatives).
template <class S>
void inertiaAndPotential(const std::vector<DhLink>& links, const Eigen::Matrix<S, Eigen::Dynamic, 1>& q,
                         const Eigen::Vector3d& gravity, Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& M, S& U) {
  const int n = static_cast<int>(links.size());
  using Mat4 = Eigen::Matrix<S, 4, 4>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  std::vector<Mat4> T(n + 1);
  T[0] = Mat4::Identity();
  for (int i = 0; i < n; ++i) {
    const auto& r = links[i].row;
    T[i + 1] = T[i] * dh<S>(r.alpha, r.a, r.d, S(r.theta) + q[i]);
  }
  M.setZero(n, n);
  U = S(0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix<S, 3, 3> R = T[i + 1].template block<3, 3>(0, 0);
    const Vec3 pc = T[i + 1].template block<3, 3>(0, 0) * links[i].com_i.cast<S>() + T[i + 1].template block<3, 1>(0, 3);
    Eigen::Matrix<S, 3, Eigen::Dynamic> Jv(3, n), Jw(3, n);
    Jv.setZero();
    Jw.setZero();
    for (int j = 0; j <= i; ++j) {
      const Vec3 z = T[j].template block<3, 1>(0, 2), o = T[j].template block<3, 1>(0, 3);
      Jw.col(j) = z;
      Jv.col(j) = z.cross(pc - o);
    }
    const Eigen::Matrix<S, 3, 3> I0 = R * links[i].inertia_i.cast<S>() * R.transpose();
    M += S(links[i].mass) * Jv.transpose() * Jv + Jw.transpose() * I0 * Jw;
    U -= S(links[i].mass) * gravity.cast<S>().dot(pc);
  }
}

}  // namespace

std::vector<Eigen::Matrix4d> dhFrames(const std::vector<DhLink>& links, const Eigen::VectorXd& q) {
  std::vector<Eigen::Matrix4d> out;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (size_t i = 0; i < links.size(); ++i) {
    DhRow r = links[i].row;
    r.theta += q[i];
    T = T * dhTransform(r);
    out.push_back(T);
  }
  return out;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> dhPointJacobian(const std::vector<DhLink>& links, const Eigen::VectorXd& q,
                                                         const Eigen::Vector3d& p_W, const Eigen::Matrix4d& T_W0) {
  const auto frames = dhFrames(links, q);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, links.size());
  for (size_t j = 0; j < links.size(); ++j) {
    const Eigen::Matrix4d T = T_W0 * (j == 0 ? Eigen::Matrix4d::Identity() : frames[j - 1]);
    J.col(j) = T.block<3, 1>(0, 2).cross(p_W - T.block<3, 1>(0, 3));
  }
  return J;
}

DhDynamics dhDynamics(const std::vector<DhLink>& links, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::Vector3d& gravity) {
  const int n = static_cast<int>(links.size());
  Eigen::Matrix<AD, Eigen::Dynamic, 1> qa(n);
  for (int i = 0; i < n; ++i) qa[i] = AD(q[i], n, i);  // seed d/dq_i
  Eigen::Matrix<AD, Eigen::Dynamic, Eigen::Dynamic> Ma;
  AD Ua;
  inertiaAndPotential<AD>(links, qa, gravity, Ma, Ua);

  DhDynamics out;
  out.M.resize(n, n);
  std::vector<Eigen::MatrixXd> dM(n, Eigen::MatrixXd(n, n));  // dM[k] = dM/dq_k
  for (int r = 0; r < n; ++r) {
    for (int s = 0; s < n; ++s) {
      out.M(r, s) = Ma(r, s).value();
      for (int k = 0; k < n; ++k) {
        dM[k](r, s) = Ma(r, s).derivatives().size() ? Ma(r, s).derivatives()[k] : 0.0;
      }
    }
  }
  out.c.setZero(n);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double gamma = 0.5 * (dM[i](k, j) + dM[j](k, i) - dM[k](i, j));
        out.c[k] += gamma * qd[i] * qd[j];
      }
    }
  }
  out.g.setZero(n);
  if (Ua.derivatives().size()) out.g = Ua.derivatives();
  return out;
}

}  // namespace robosim::reference
