// NumPy views onto robosim's own buffers, for the Python module: no copy is made; the array's base
// object keeps its owner alive where one is given. Views of what a controller is handed (the
// observation, the state) are read-only; the outputs it fills are writable.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Dense>

namespace robosim::python {

namespace py = pybind11;

// A 1-D view of n doubles at `data`, `stride` doubles apart.
py::array vectorView(const double* data, py::ssize_t n, py::ssize_t stride, py::handle base, bool writable);
// A 2-D view (rows x cols) with the strides of a column-major (Eigen's default) or row-major matrix.
py::array matrixView(const double* data, py::ssize_t rows, py::ssize_t cols, bool column_major, py::handle base, bool writable);

inline py::array view(const Eigen::VectorXd& v, py::handle base) { return vectorView(v.data(), v.size(), 1, base, false); }
inline py::array view(const Eigen::MatrixXd& m, py::handle base) { return matrixView(m.data(), m.rows(), m.cols(), true, base, false); }
inline py::array writableView(Eigen::Ref<Eigen::VectorXd> v, py::handle base) {
  return vectorView(v.data(), v.size(), v.innerStride(), base, true);
}

}  // namespace robosim::python
