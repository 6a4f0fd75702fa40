// A controller written in Python (a class deriving from robosim.Controller) as the simulation sees
// it: a core::Controller whose every call acquires the GIL, hands the Python object NumPy views of
// robosim's own buffers (the observation, the state, the outputs: no copy), and turns a Python
// exception into what a plug-in's failure becomes (controllers/guarded_controller.h):
//   - in name(), command_kind(), request(), state(), signals(), configure(): the run does not start,
//     and robosim.run raises that exception (PythonControllerError holds it on the C++ side);
//   - in reset(), compute(), end_trial(): the run stops as a simulation failure, the traceback's text
//     in its error.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "controllers/registry.h"
#include "core/controller.h"
#include "core/task.h"

namespace robosim::python {

namespace py = pybind11;

// What the Python object sees of the observation, the outputs, and at configure() the model and task.
struct ObservationView {
  const core::Observation* obs = nullptr;
};
struct OutputView {
  core::ControllerOutput* out = nullptr;
};
struct ModelView {
  const core::ModelTerms* terms = nullptr;
  std::shared_ptr<const core::Task> task;
  std::vector<std::string> frames;
};

// A Python exception met while a run was being configured, kept (with the GIL held) until robosim.run
// re-raises it once the C++ call returns.
class PythonErrorSlot {
 public:
  void keep();  // the Python error now set (PyErr_Occurred), taken over
  bool empty() const { return !type_; }
  void restore();  // sets it again as the current Python error
  ~PythonErrorSlot();

 private:
  PyObject *type_ = nullptr, *value_ = nullptr, *trace_ = nullptr;
};

// The controller factory of a Python controller object, for app::EmbeddedRun: its parameters come from
// the object's `parameters` attribute (robosim.Param entries), `implements` from its attribute of that
// name. Holds a reference to `controller` (released with the GIL).
std::shared_ptr<const controllers::ControllerFactory> pythonControllerFactory(py::object controller,
                                                                               std::shared_ptr<PythonErrorSlot> errors,
                                                                               std::string& implements);

// A KeyboardInterrupt (Ctrl-C) that Python raised inside a controller's method on this thread: the
// run stops there as interrupted, not failed (robosim.run's stop request reads it). Cleared by take.
void noteKeyboardInterrupt();
bool keyboardInterruptNoted();
void clearKeyboardInterrupt();

// The traceback of the Python error now set, as Python prints it (and the error cleared).
std::string takePythonErrorText();

}  // namespace robosim::python
