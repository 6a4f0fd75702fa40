#include "python/py_views.h"

namespace robosim::python {

namespace {
// A base for views without an owner (pybind11 copies the data when given none): None, which owns
// nothing, so the array never frees robosim's memory.
py::handle noOwner() { return Py_None; }

py::array finish(py::array a, bool writable) {
  if (!writable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
}  // namespace

py::array vectorView(const double* data, py::ssize_t n, py::ssize_t stride, py::handle base, bool writable) {
  py::array a(py::dtype::of<double>(), {n}, {stride * static_cast<py::ssize_t>(sizeof(double))}, data,
              base ? base : noOwner());
  return finish(std::move(a), writable);
}

py::array matrixView(const double* data, py::ssize_t rows, py::ssize_t cols, bool column_major, py::handle base, bool writable) {
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  const std::vector<py::ssize_t> strides = column_major ? std::vector<py::ssize_t>{d, rows * d} : std::vector<py::ssize_t>{cols * d, d};
  py::array a(py::dtype::of<double>(), {rows, cols}, strides, data, base ? base : noOwner());
  return finish(std::move(a), writable);
}

}  // namespace robosim::python
