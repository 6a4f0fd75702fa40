// Model terms a controller needs, computed by MuJoCo for one model at one state:
// inertia M(q), bias c(q,qd) + g(q), and the position, Jacobian and J̇(q)q̇ of a point.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "sim/model_loader.h"

namespace robosim::sim {

class ModelTerms {
 public:
  using RowMatrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

  // m: the controller model (not owned, must outlive this). point: name of a site, or of
  // a body (its frame origin), whose position/Jacobian are the task quantities.
  ModelTerms(const mjModel* m, const std::string& point);

  // Computes every term at (q, qd) on this object's own mjData.
  // q: (nq), qd: (nv). Allocates nothing.
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

  // Reads the terms from `d`, an mjData of the same model on which the position and
  // velocity stages have run (as inside mjcb_control). Allocates nothing.
  void extract(const mjData* d);

  const mjModel* model() const { return m_; }
  int nv() const { return m_->nv; }
  const Eigen::MatrixXd& M() const { return M_; }          // (nv x nv) inertia
  const Eigen::VectorXd& bias() const { return bias_; }    // (nv) c(q,qd) + g(q)
  const Eigen::Vector3d& p() const { return p_W_; }        // (3) point position, world [m]
  const RowMatrix3X& J() const { return J_W_; }            // (3 x nv) point linear Jacobian
  const Eigen::Vector3d& Jdot_qd() const { return Jdqd_W_; }  // (3) J̇ q̇, world [m/s^2]

 private:
  const mjModel* m_;
  DataPtr own_;
  int site_ = -1;
  int body_ = -1;
  std::vector<int> chain_dofs_;  // dofs moving the point's body (its ancestors' dofs)
  Eigen::MatrixXd M_;
  Eigen::VectorXd bias_;
  Eigen::Vector3d p_W_, Jdqd_W_;
  RowMatrix3X J_W_;
};

}  // namespace robosim::sim
