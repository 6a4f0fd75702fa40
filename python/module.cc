// The Python module robosim._robosim (imported by robosim/__init__.py): the scenario catalog, its
// parameters, and robosim.run — the scenario binary's own code path (app/embedded_run.h), with the GIL
// released while C++ runs — returning a Result of NumPy arrays; the views a Python controller is
// handed (python/py_controller.h).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/embedded_run.h"
#include "app/run_status.h"
#include "core/errors.h"
#include "python/classic_locale.h"
#include "python/py_controller.h"
#include "python/py_views.h"
#include "scenarios/catalog.h"
#include "scenarios/runner.h"

namespace robosim::python {
namespace {

// The module's exception types (robosim.ParamError, robosim.ModelError), set at import.
PyObject* g_param_error = nullptr;
PyObject* g_model_error = nullptr;

[[noreturn]] void raise(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

// The same, the exception carrying the run's status as every door names it (e.status: bad_input,
// output_failed, ...), so that a script can sort a refusal as the binary's exit code does.
[[noreturn]] void raiseStatus(PyObject* type, const std::string& message, const std::string& status) {
  py::object error = py::reinterpret_borrow<py::object>(type)(message);
  error.attr("status") = status;
  PyErr_SetObject(type, error.ptr());
  throw py::error_already_set();
}

// summary.json's JSON as Python objects: dicts, lists, floats, ints, str, bool, None.
py::object toPython(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& x : j) l.append(toPython(x));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = toPython(v);
      return d;
    }
    default: return py::none();
  }
}

// A value of the exercise: a float, or (a list of numbers, nested) a NumPy array of floats.
py::object valueToPython(const nlohmann::json& j) {
  if (j.is_number()) return py::float_(j.get<double>());
  if (j.is_array() && !j.empty()) {
    bool numbers = true;
    for (const auto& x : j) numbers = numbers && (x.is_number() || x.is_array());
    if (numbers) return py::module_::import("numpy").attr("asarray")(toPython(j), "float64");
  }
  return toPython(j);
}

// "--set KEY=VALUE" text of a Python value: numbers round-trip (%.17g), sequences as comma lists.
std::string valueText(const py::handle v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
    if (!py::hasattr(v, "__len__")) {
      double x = 0;
      try {
        x = v.cast<double>();
      } catch (const std::exception&) {  // 10**400: no double holds it
        const std::string text = py::repr(v).cast<std::string>();
        throw scenarios::ParamError((text.size() > 40 ? "a number of " + std::to_string(text.size()) + " digits" : text) +
                                    " is too large for a double (|x| > 1.8e308)");
      }
      char buf[40];
      std::snprintf(buf, sizeof(buf), "%.17g", x);
      return buf;
    }
  }
  if (py::hasattr(v, "__iter__")) {
    std::string text;
    for (const py::handle x : v) text += (text.empty() ? "" : ",") + valueText(x);
    return text;
  }
  return py::str(v).cast<std::string>();
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// What robosim.run returns.
struct Result {
  std::string status;
  py::object error, values, checks, notes, log, units, summary;
  int exit_code = 0;
};

// The log as NumPy views onto the run's own recorder (no copy per column); the capsule keeps the run.
py::dict logViews(std::shared_ptr<scenarios::Runner> runner) {
  py::capsule owner(new std::shared_ptr<scenarios::Runner>(runner),
                    [](void* p) { delete static_cast<std::shared_ptr<scenarios::Runner>*>(p); });
  const sim::Recorder& log = runner->run().log();
  py::dict out;
  for (size_t c = 0; c < log.columns().size(); ++c) {
    const auto [data, stride] = log.columnData(c);
    out[py::str(log.columns()[c])] = vectorView(data, static_cast<py::ssize_t>(log.rows()), static_cast<py::ssize_t>(stride), owner, false);
  }
  return out;
}

Result makeResult(app::EmbeddedRun& e, int code) {
  Result r;
  r.exit_code = code;
  const nlohmann::json& s = e.summary;
  r.status = s.value("status", "");
  r.error = s.contains("error") ? py::object(py::str(s["error"].get<std::string>())) : py::object(py::none());
  py::dict values;
  if (s.contains("values")) {
    for (const auto& [k, v] : s["values"].items()) values[py::str(k)] = valueToPython(v);
  }
  r.values = values;
  r.checks = toPython(s.value("checks", nlohmann::json::array()));
  r.notes = toPython(s.value("notes", nlohmann::json::array()));
  r.units = toPython(s.value("units", nlohmann::json::object()));
  r.summary = toPython(s);
  r.log = e.runner ? py::object(logViews(std::shared_ptr<scenarios::Runner>(std::move(e.runner)))) : py::object(py::dict());
  return r;
}

// The stop request of a run made from Python's main thread: Ctrl-C (KeyboardInterrupt) stops it.
// Python's own SIGINT handler only sets a flag; it is checked (with the GIL) every 20 ms.
std::function<bool()> keyboardInterruptPoll() {
  clearKeyboardInterrupt();
  if (PyGILState_Check() == 0 || !py::module_::import("threading").attr("current_thread")().is(
                                     py::module_::import("threading").attr("main_thread")())) {
    return [] { return keyboardInterruptNoted(); };  // only the main thread gets Ctrl-C
  }
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [last] {
    if (keyboardInterruptNoted()) return true;  // met inside a Python controller's call
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(20)) return false;
    *last = now;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() == 0) return false;
    PyErr_Clear();  // the KeyboardInterrupt becomes the run's status
    return true;
  };
}

const char* kRunDoc = R"(Runs one exercise, as its scenario binary does, and returns a Result.

Arguments:
  name            the scenario (robosim.scenarios())
  set             {key: value} parameters of the exercise (robosim.params(name)); vectors as lists
  duration, dt    simulated time of one trial and the integration step [s] (default: the scenario's)
  integrator      'rk4' or 'euler'; timing: 'continuous' or 'sampled' (default: the scenario's)
  render          'none' (default), 'png', 'mp4' or 'all': the pictures, into `out`
  out             a folder: written exactly as the scenario binary writes it (summary.json, log.csv,
                  pictures); None (default): nothing is written
  controller      None: the exercise's own law; a registered controller's name or a plug-in's .so
                  file; or an instance of a robosim.Controller subclass (a Python controller)
  controller_set  {key: value} parameters of the controller

The Result has status ('ok', 'checks_failed', 'incomplete', 'simulation_failed', 'interrupted',
'output_failed'), error, values (floats and NumPy arrays), checks (dicts with the keys of
summary.json's checks), notes, log (column -> read-only NumPy view of the run's log), units
(column -> unit), summary (the dict summary.json holds) and exit_code (the binary's).

Raises robosim.ParamError (a ValueError) for bad parameters, robosim.ModelError for a model that
does not fit, OSError for an output that cannot be written, and a Python controller's own exception
when it fails while the run is configured. Ctrl-C stops the run: status 'interrupted', with the log
up to there. The GIL is released while the simulation runs; a Python controller takes it for each call.)";

Result run(const std::string& name, const py::object& set, const py::object& duration, const py::object& dt,
           const py::object& integrator, const py::object& timing, const std::string& render, const py::object& out,
           const py::object& controller, const py::object& controller_set) {
  const ClassicLocale classic;  // robosim's numbers as text, whatever the host's LC_NUMERIC
  const scenarios::ScenarioEntry* entry = nullptr;
  try {
    entry = &scenarios::findScenario(name);
  } catch (const std::exception& e) {
    raiseStatus(g_param_error, e.what(), "bad_input");
  }
  if (render != "none" && render != "png" && render != "mp4" && render != "all") {
    raise(g_param_error, "render: '" + render + "' is not one of none, png, mp4, all");
  }
  // A number of the command line, from any Python number (a string that is not one is refused by name).
  const auto seconds = [](const py::object& v, const char* what) {
    try {
      return number(py::float_(v).cast<double>());
    } catch (const py::error_already_set&) {
      raiseStatus(g_param_error, std::string(what) + ": " + py::repr(v).cast<std::string>() + " is not a number of seconds", "bad_input");
    }
  };
  std::vector<std::string> args = {name, "--quiet", "--render", render};
  // A value no double holds (10**400) is refused by its key, as --set refuses it.
  const auto keyValue = [](const char* what, const py::handle k, const py::handle v) {
    const std::string key = py::str(k).cast<std::string>();
    try {
      return key + "=" + valueText(v);
    } catch (const scenarios::ParamError& e) {
      raiseStatus(g_param_error, std::string(what) + ": parameter '" + key + "': " + e.what(), "bad_input");
    }
  };
  if (!set.is_none()) {
    for (const auto& [k, v] : set.cast<py::dict>()) args.insert(args.end(), {"--set", keyValue("set", k, v)});
  }
  if (!duration.is_none()) args.insert(args.end(), {"--duration", seconds(duration, "duration")});
  if (!dt.is_none()) args.insert(args.end(), {"--dt", seconds(dt, "dt")});
  if (!integrator.is_none()) args.insert(args.end(), {"--set", "integrator=" + py::str(integrator).cast<std::string>()});
  if (!timing.is_none()) args.insert(args.end(), {"--set", "timing=" + py::str(timing).cast<std::string>()});
  if (!controller_set.is_none()) {
    for (const auto& [k, v] : controller_set.cast<py::dict>()) {
      args.insert(args.end(), {"--controller-set", keyValue("controller_set", k, v)});
    }
  }
  app::EmbeddedRun e;
  e.write_outputs = !out.is_none();
  if (!e.write_outputs && render != "none") raise(g_param_error, "render='" + render + "' draws into a folder: give out=FOLDER");
  if (e.write_outputs) {
    const std::string folder = py::str(py::module_::import("os").attr("fspath")(out)).cast<std::string>();
    args.insert(args.end(), {"--out", folder});
  }
  auto errors = std::make_shared<PythonErrorSlot>();
  if (!controller.is_none()) {
    if (py::isinstance<py::str>(controller) || py::hasattr(controller, "__fspath__")) {
      args.insert(args.end(), {"--controller", py::str(py::module_::import("os").attr("fspath")(controller)).cast<std::string>()});
    } else if (py::isinstance(controller, py::module_::import("robosim").attr("Controller"))) {
      try {
        e.controller = pythonControllerFactory(controller, errors, e.implements);
      } catch (const core::ConfigError& x) {
        raiseStatus(g_param_error, x.what(), "bad_input");
      }
      e.summary_extra["python_controller"] = {{"name", e.controller->name},
                                              {"class", py::str(py::type::of(controller).attr("__qualname__")).cast<std::string>()},
                                              {"implements", e.implements}};
    } else {
      throw py::type_error("controller: a registered controller's name, a plug-in's file, or a robosim.Controller instance");
    }
  }
  e.stop = keyboardInterruptPoll();
  e.stop_reason = "interrupted (KeyboardInterrupt)";
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int code = 0;
  {
    py::gil_scoped_release release;
    code = app::runScenarioCli(*entry, static_cast<int>(args.size()), argv.data(), &e);
  }
  if (!errors->empty()) {
    errors->restore();
    throw py::error_already_set();
  }
  // What the run's status means for Python (app/run_status.h: the same table as the exit codes).
  std::string message = code == app::kExitBadInput && !e.error.empty() ? e.error : e.messages;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  switch (app::pythonReport(e.status)) {
    case app::PythonReport::kParamError: raiseStatus(g_param_error, message, e.status.status);
    case app::PythonReport::kModelError: raiseStatus(g_model_error, message, e.status.status);
    case app::PythonReport::kOSError: raiseStatus(PyExc_OSError, message, e.status.status);
    case app::PythonReport::kResult: break;
  }
  return makeResult(e, code);
}

py::list scenarioList() {
  static std::vector<std::map<std::string, std::string>> cache;
  static std::once_flag once;
  std::call_once(once, [] {
    for (const auto& entry : scenarios::scenarioCatalog()) {
      const auto probe = entry.make();
      const scenarios::ScenarioInfo info = probe->info();
      std::string controller = "none";
      try {  // the exercise's own law, as its plan names it
        scenarios::Runner r(entry.make, scenarios::makeParamSet(*probe), info.duration_s, info.dt_s);
        r.prepare();
        controller = r.controllerName();
      } catch (const std::exception&) {
      }
      cache.push_back({{"name", entry.name}, {"seed", info.seed}, {"robot", info.robot}, {"controller", controller},
                       {"description", info.description}});
    }
  });
  py::list out;
  for (const auto& s : cache) out.append(py::cast(s));
  return out;
}

py::list paramList(const std::string& name) {
  const ClassicLocale classic;
  const scenarios::ScenarioEntry* entry = nullptr;
  try {
    entry = &scenarios::findScenario(name);
  } catch (const std::exception& e) {
    raise(g_param_error, e.what());
  }
  const auto probe = entry->make();
  const scenarios::ParamSet params = scenarios::makeParamSet(*probe);
  py::list out;
  for (const auto& s : params.specs()) {
    py::dict d;
    d["key"] = s.key;
    if (s.kind == core::ParamSpec::Kind::kNumber) d["default"] = s.number_default.front();
    else if (s.kind == core::ParamSpec::Kind::kVector) d["default"] = s.number_default;
    else d["default"] = s.text_default;
    d["unit"] = s.unit;
    d["meaning"] = s.meaning;
    d["range"] = s.rangeText();
    if (s.kind == core::ParamSpec::Kind::kChoice) d["choices"] = s.choices;
    out.append(d);
  }
  return out;
}

const core::Observation& current(const ObservationView& v) {
  if (!v.obs) throw py::value_error("this observation is only valid inside the controller's call (copy what you keep)");
  return *v.obs;
}
core::ControllerOutput& current(const OutputView& v) {
  if (!v.out) throw py::value_error("this output is only valid inside compute()");
  return *v.out;
}
const core::ModelTerms& terms(const ObservationView& v) {
  const core::Observation& o = current(v);
  if (!o.model) throw py::value_error("the observation carries no model terms");
  return *o.model;
}

// out.command = array: copied into robosim's buffer when the sizes agree.
void assign(Eigen::Ref<Eigen::VectorXd> target, const py::array_t<double, py::array::forcecast>& a, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != target.size()) {
    throw py::value_error(std::string(what) + " has " + std::to_string(target.size()) + " entries; got an array of shape (" +
                          (a.ndim() == 1 ? std::to_string(a.shape(0)) : std::to_string(a.ndim()) + "-D") +
                          "): write into it, e.g. out.command[:] = values");
  }
  for (py::ssize_t i = 0; i < a.shape(0); ++i) target[i] = a.at(i);
}

py::dict frameDict(const core::Frame& f) {
  py::dict d;
  d["name"] = f.name;
  d["p"] = view(Eigen::VectorXd(f.p), py::handle()).attr("copy")();
  d["R"] = py::array_t<double>({3, 3}, {sizeof(double), 3 * sizeof(double)}, f.R.data());
  d["J"] = matrixView(f.J.data(), 6, f.J.cols(), false, py::handle(), false).attr("copy")();
  d["Jdot_qd"] = py::array_t<double>({6}, {sizeof(double)}, f.Jdot_qd.data());
  return d;
}

// A reference's (x, xd, xdd) at t.
py::tuple evaluate(const core::Reference& r, double t) {
  Eigen::VectorXd x(r.dim()), xd(r.dim()), xdd(r.dim());
  r.evaluate(t, x, xd, xdd);
  const auto arr = [](const Eigen::VectorXd& v) { return py::array_t<double>(v.size(), v.data()); };
  return py::make_tuple(arr(x), arr(xd), arr(xdd));
}

}  // namespace

PYBIND11_MODULE(_robosim, m) {
  m.doc() = "robosim's C++ core (use the robosim package: import robosim)";
  g_param_error = PyErr_NewExceptionWithDoc("robosim.ParamError", "A parameter or option robosim refuses (a ValueError).",
                                            PyExc_ValueError, nullptr);
  g_model_error = PyErr_NewExceptionWithDoc("robosim.ModelError", "A model file that does not fit the exercise (a ValueError).",
                                            PyExc_ValueError, nullptr);
  m.attr("ParamError") = py::handle(g_param_error);
  m.attr("ModelError") = py::handle(g_model_error);

  py::enum_<core::CommandKind>(m, "CommandKind", "What a controller commands: joint torques/forces, or joint velocities.")
      .value("TORQUE", core::CommandKind::kTorque)
      .value("JOINT_VELOCITY", core::CommandKind::kJointVelocity);

  py::class_<Result>(m, "Result", "What robosim.run returns (help(robosim.run)).")
      .def_readonly("status", &Result::status, "ok | checks_failed | incomplete | simulation_failed | interrupted | output_failed")
      .def_readonly("error", &Result::error, "what stopped the run (None when nothing did)")
      .def_readonly("values", &Result::values, "the exercise's named values: floats and NumPy arrays")
      .def_readonly("checks", &Result::checks, "the checks, as summary.json's: name, expected, actual, tol, pass, skipped, source, ...")
      .def_readonly("notes", &Result::notes, "what no check expresses (a joint limit reached, ...)")
      .def_readonly("log", &Result::log, "column name -> read-only NumPy view of the run's log (every step)")
      .def_readonly("units", &Result::units, "column name -> unit")
      .def_readonly("summary", &Result::summary, "the dict summary.json holds")
      .def_readonly("exit_code", &Result::exit_code, "the scenario binary's exit code for the same run")
      .def("__repr__", [](const Result& r) {
        return "<robosim.Result status=" + r.status + ", " + std::to_string(py::len(r.checks)) + " checks, " +
               std::to_string(py::len(r.log)) + " log columns>";
      });

  py::class_<ObservationView>(m, "Observation", "What a controller sees at one evaluation (valid during the call only).")
      .def_property_readonly("t", [](const ObservationView& v) { return current(v).t; }, "time within the trial [s]")
      .def_property_readonly("trial", [](const ObservationView& v) { return current(v).trial; }, "0-based trial index")
      .def_property_readonly("q", [](const ObservationView& v) { return view(current(v).q, py::handle()); }, "(nq) joint positions")
      .def_property_readonly("qd", [](const ObservationView& v) { return view(current(v).qd, py::handle()); }, "(nv) joint velocities")
      .def_property_readonly("sensors", [](const ObservationView& v) {
        py::list l;
        for (const auto& s : current(v).sensors) l.append(view(s, py::handle()));
        return l;
      }, "the requested sensors' readings, in request order")
      .def_property_readonly("M", [](const ObservationView& v) { return view(terms(v).M(), py::handle()); }, "(nv x nv) inertia M(q)")
      .def_property_readonly("g", [](const ObservationView& v) { return view(terms(v).gravity(), py::handle()); }, "(nv) gravity g(q)")
      .def_property_readonly("c", [](const ObservationView& v) { return view(terms(v).coriolis(), py::handle()); }, "(nv) c(q, qd) = C(q, qd) qd")
      .def_property_readonly("bias", [](const ObservationView& v) { return view(terms(v).bias(), py::handle()); }, "(nv) c + g")
      .def_property_readonly("passive", [](const ObservationView& v) { return view(terms(v).passive(), py::handle()); },
                             "(nv) passive forces (springs, dampers) of the controller model")
      .def("coriolis_times", [](const ObservationView& v, const Eigen::VectorXd& w) {
        const core::ModelTerms& t = terms(v);
        if (w.size() != t.model()->nv) throw py::value_error("coriolis_times(v): v needs nv = " + std::to_string(t.model()->nv) + " entries");
        Eigen::VectorXd out(w.size());
        t.coriolisTimes(w, out);
        return out;
      }, py::arg("v"), "C(q, qd) v (request() coriolis_products=True)")
      .def("frame", [](const ObservationView& v, int i) {
        const core::ModelTerms& t = terms(v);
        if (i < 0 || i >= t.frameCount()) throw py::index_error("frame " + std::to_string(i) + ": request() asked for " + std::to_string(t.frameCount()));
        return frameDict(t.frame(i));
      }, py::arg("i"), "the i-th requested frame: p (3), R (3 x 3), J (6 x nv), Jdot_qd (6)");

  py::class_<OutputView>(m, "Output", "What compute() writes: views onto robosim's buffers (write into them).")
      .def_property("command", [](const OutputView& v) { return writableView(current(v).command.value, py::handle()); },
                    [](const OutputView& v, const py::array_t<double, py::array::forcecast>& a) { assign(current(v).command.value, a, "out.command"); },
                    "(nv) joint torques/forces, or joint velocities")
      .def_property("state_dot", [](const OutputView& v) { return writableView(current(v).state_dot, py::handle()); },
                    [](const OutputView& v, const py::array_t<double, py::array::forcecast>& a) { assign(current(v).state_dot, a, "out.state_dot"); },
                    "d/dt of the controller's state, one entry per state()")
      .def_property("signals", [](const OutputView& v) { return writableView(current(v).signals, py::handle()); },
                    [](const OutputView& v, const py::array_t<double, py::array::forcecast>& a) { assign(current(v).signals, a, "out.signals"); },
                    "the published signals, one per signals()");

  py::class_<ModelView>(m, "Model", "The controller model and the exercise's task, at configure().")
      .def_property_readonly("nq", [](const ModelView& v) { return v.terms->model()->nq; }, "joint positions of the controller model")
      .def_property_readonly("nv", [](const ModelView& v) { return v.terms->model()->nv; }, "dofs (joint velocities) of the controller model")
      .def_property_readonly("dof_names", [](const ModelView& v) {
        std::vector<std::string> n;
        for (int i = 0; i < v.terms->model()->nv; ++i) n.push_back(v.terms->dofName(i));
        return n;
      }, "the dofs' names (a one-dof joint's dof carries the joint's name)")
      .def_property_readonly("dof_units", [](const ModelView& v) {
        std::vector<std::string> n;
        for (int i = 0; i < v.terms->model()->nv; ++i) n.push_back(v.terms->dofUnit(i));
        return n;
      }, "the dofs' units: 'rad' or 'm'")
      .def("dof_of_joint", [](const ModelView& v, const std::string& joint) { return v.terms->dofOfJoint(joint); }, py::arg("joint"),
           "the dof index of a one-dof joint (raises for a joint the model lacks)")
      .def_property_readonly("actuated", [](const ModelView& v) { return v.terms->actuated(); }, "per dof: commanded or passive")
      .def_property_readonly("frames", [](const ModelView& v) { return v.frames; }, "the frames request() asked for, in obs.frame(i) order")
      .def_property_readonly("joints", [](const ModelView& v) { return v.task->joints; }, "the joints of the joint reference")
      .def("joint_reference", [](const ModelView& v, double t) {
        if (!v.task->joint_reference) throw py::value_error("the exercise states no joint reference");
        return evaluate(*v.task->joint_reference, t);
      }, py::arg("t"), "(q_d, qd_d, qdd_d) at t [s]")
      .def_property_readonly("point_frame", [](const ModelView& v) {
        return v.task->point ? py::object(py::str(v.task->point->frame)) : py::object(py::none());
      }, "the frame of the task point (request it to observe it)")
      .def("point_reference", [](const ModelView& v, double t) {
        if (!v.task->point) throw py::value_error("the exercise states no task-space point");
        return evaluate(*v.task->point->reference, t);
      }, py::arg("t"), "(p_d, pd_d, pdd_d) at t [s] along the task's axes")
      .def_property_readonly("point_axes", [](const ModelView& v) {
        return v.task->point ? py::cast(v.task->point->axes) : py::object(py::none());
      }, "world coordinates of the task point: 0-2 x, y, z")
      .def("task_frame", [](const ModelView& v, double t) {
        if (!v.task->point || !v.task->point->task_frame) throw py::value_error("the exercise states no task frame");
        const auto& f = *v.task->point->task_frame;
        Eigen::MatrixXd R(f.dim(), f.dim()), Omega(f.dim(), f.dim());
        f.evaluate(t, R, Omega);
        return py::make_tuple(matrixView(R.data(), R.rows(), R.cols(), true, py::handle(), false).attr("copy")(),
                              matrixView(Omega.data(), Omega.rows(), Omega.cols(), true, py::handle(), false).attr("copy")());
      }, py::arg("t"), "(R, Omega) at t: R's columns are the task axes")
      .def("regressor", [](const ModelView& v, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& vv,
                           const Eigen::VectorXd& a) {
        if (!v.task->regressor) throw py::value_error("the exercise states no unknown part of the plant");
        const core::Regressor& reg = *v.task->regressor;
        const long n = reg.dofs();
        for (const Eigen::VectorXd* x : {&q, &qd, &vv, &a}) {
          if (x->size() != n) throw py::value_error("regressor(q, qd, v, a): each needs " + std::to_string(n) + " entries");
        }
        Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, static_cast<long>(reg.coefficients().size()));  // sized: evaluate() allocates nothing
        reg.evaluate(q, qd, vv, a, Y);
        return Y;
      }, py::arg("q"), py::arg("qd"), py::arg("v"), py::arg("a"), "Y(q, qd, v, a): the unknown part of the dynamics is Y rho")
      .def_property_readonly("regressor_coefficients", [](const ModelView& v) {
        return v.task->regressor ? v.task->regressor->coefficients() : std::vector<std::string>{};
      }, "the names of the unknown coefficients rho (the columns of regressor()); empty without one")
      .def_property_readonly("command_kind", [](const ModelView& v) { return v.task->command; },
                             "what the exercise's plant takes: robosim.CommandKind.TORQUE or JOINT_VELOCITY");

  m.def("run", &run, kRunDoc, py::arg("name"), py::kw_only(), py::arg("set") = py::none(), py::arg("duration") = py::none(),
        py::arg("dt") = py::none(), py::arg("integrator") = py::none(), py::arg("timing") = py::none(),
        py::arg("render") = "none", py::arg("out") = py::none(), py::arg("controller") = py::none(),
        py::arg("controller_set") = py::none());
  m.def("scenarios", &scenarioList,
        "Every scenario: a list of dicts with name, seed (the exam exercise), robot, controller (the exercise's own law), "
        "description.");
  m.def("params", &paramList, py::arg("name"),
        "The parameters of a scenario (its --list-params table): dicts with key, default, unit, meaning, range (and "
        "choices). Raises robosim.ParamError for an unknown scenario.");
}

}  // namespace robosim::python
