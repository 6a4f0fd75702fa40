#include "python/py_controller.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/errors.h"
#include "python/py_views.h"

namespace robosim::python {

namespace {

// A parameter's value as Python sees it: a float, a list of floats, or a string.
py::object paramValue(const core::ParamSet& params, const core::ParamSpec& s) {
  switch (s.kind) {
    case core::ParamSpec::Kind::kNumber: return py::float_(params.number(s.key));
    case core::ParamSpec::Kind::kVector: return py::cast(params.numbers(s.key));
    default: return py::str(params.text(s.key));
  }
}

std::vector<core::SignalSpec> signalSpecs(const py::object& list, const char* what) {
  std::vector<core::SignalSpec> out;
  for (const py::handle item : list) {
    const auto t = py::reinterpret_borrow<py::tuple>(py::tuple(py::reinterpret_borrow<py::object>(item)));
    if (t.size() != 3) throw py::value_error(std::string(what) + "(): each entry is (name, unit, meaning)");
    out.push_back({t[0].cast<std::string>(), t[1].cast<std::string>(), t[2].cast<std::string>()});
  }
  return out;
}

class PyController final : public core::Controller {
 public:
  PyController(py::object object, std::shared_ptr<const core::Task> task, const core::ParamSet& params,
               std::shared_ptr<PythonErrorSlot> errors)
      : task_(std::move(task)), errors_(std::move(errors)) {
    py::gil_scoped_acquire gil;
    object_ = std::move(object);
    configured([&] {
      py::dict p;
      for (const auto& s : params.specs()) p[py::str(s.key)] = paramValue(params, s);
      object_.attr("p") = p;
      name_ = py::str(object_.attr("name")()).cast<std::string>();
      kind_ = object_.attr("command_kind")().cast<core::CommandKind>();
      const py::object r = object_.attr("request")();
      if (!r.is_none()) {
        const py::dict d = r.cast<py::dict>();
        for (const auto& [key, value] : d) {
          const std::string k = py::str(key);
          if (k == "frames") request_.frames = value.cast<std::vector<std::string>>();
          else if (k == "sensors") request_.sensors = value.cast<std::vector<std::string>>();
          else if (k == "coriolis_products") request_.coriolis_products = value.cast<bool>();
          else throw py::value_error("request(): unknown key '" + k + "' (frames, sensors, coriolis_products)");
        }
      }
      state_ = signalSpecs(object_.attr("state")(), "state");
      signals_ = signalSpecs(object_.attr("signals")(), "signals");
      compute_ = object_.attr("compute");
      reset_ = object_.attr("reset");
      end_trial_ = object_.attr("end_trial");
      obs_ = py::cast(ObservationView{});
      out_ = py::cast(OutputView{});
      obs_view_ = obs_.cast<ObservationView*>();
      out_view_ = out_.cast<OutputView*>();
    }, "building");
  }
  ~PyController() override {
    py::gil_scoped_acquire gil;
    compute_ = reset_ = end_trial_ = obs_ = out_ = model_ = object_ = py::object();
  }

  std::string name() const override { return name_; }
  core::CommandKind commandKind() const override { return kind_; }
  core::ObservationRequest request() const override { return request_; }
  std::vector<core::SignalSpec> state() const override { return state_; }
  std::vector<core::SignalSpec> signals() const override { return signals_; }

  void configure(const core::ModelTerms& model) override {
    py::gil_scoped_acquire gil;
    configured([&] {
      model_ = py::cast(ModelView{&model, task_, request_.frames});
      object_.attr("configure")(model_);
      // The state and signals may name what configure() learnt (the model's joints), as a plug-in's.
      state_ = signalSpecs(object_.attr("state")(), "state");
      signals_ = signalSpecs(object_.attr("signals")(), "signals");
    }, "configure()");
  }

  void reset(const core::Observation& first, Eigen::Ref<Eigen::VectorXd> x0) override {
    py::gil_scoped_acquire gil;
    observing(first, "reset()", [&] { reset_(obs_, writableView(x0, py::handle())); });
  }

  void compute(const core::Observation& obs, const Eigen::VectorXd& x, core::ControllerOutput& out) override {
    py::gil_scoped_acquire gil;
    obs_view_->obs = &obs;
    out_view_->out = &out;
    try {
      compute_(obs_, view(x, py::handle()), out_);
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt)) {  // Ctrl-C, met inside the controller: a stop, not its failure
        noteKeyboardInterrupt();
        out.failure = "interrupted (KeyboardInterrupt)";
      } else {
        e.restore();
        failure_ = "Python controller '" + name_ + "' raised in compute():\n" + takePythonErrorText();
        out.failure = failure_.c_str();
      }
    }
    // A view kept past the call refuses to be read (the buffers belong to the next call).
    obs_view_->obs = nullptr;
    out_view_->out = nullptr;
  }

  void endTrial(const core::Observation& last, const Eigen::VectorXd& x) override {
    py::gil_scoped_acquire gil;
    observing(last, "end_trial()", [&] { end_trial_(obs_, view(x, py::handle())); });
  }

 private:
  // Calls f with `obs` behind the observation view (and never after it); a Python exception ends the
  // run as a simulation failure with its traceback (the runner turns a std::exception into one).
  template <typename F>
  void observing(const core::Observation& obs, const char* call, F&& f) {
    obs_view_->obs = &obs;
    try {
      f();
    } catch (py::error_already_set& e) {
      obs_view_->obs = nullptr;
      e.restore();
      throw std::runtime_error("Python controller '" + name_ + "' raised in " + call + ":\n" + takePythonErrorText());
    }
    obs_view_->obs = nullptr;
  }
  // A Python error while the run is configured: kept for robosim.run to raise, and the run refused.
  template <typename F>
  void configured(F&& f, const char* call) {
    try {
      f();
    } catch (py::error_already_set& e) {
      e.restore();
      errors_->keep();
      throw core::ConfigError(std::string("the Python controller raised in ") + call);
    } catch (const py::cast_error& e) {
      throw core::ConfigError(std::string("the Python controller's ") + call + ": " + e.what() +
                              " (command_kind() returns robosim.CommandKind; state() and signals() lists of "
                              "(name, unit, meaning); request() a dict)");
    }
  }

  std::shared_ptr<const core::Task> task_;
  std::shared_ptr<PythonErrorSlot> errors_;
  py::object object_, compute_, reset_, end_trial_, obs_, out_, model_;
  ObservationView* obs_view_ = nullptr;
  OutputView* out_view_ = nullptr;
  std::string name_;
  core::CommandKind kind_ = core::CommandKind::kTorque;
  core::ObservationRequest request_;
  std::vector<core::SignalSpec> state_, signals_;
  std::string failure_;
};

}  // namespace

namespace {
thread_local bool t_keyboard_interrupt = false;
}  // namespace

void noteKeyboardInterrupt() { t_keyboard_interrupt = true; }
bool keyboardInterruptNoted() { return t_keyboard_interrupt; }
void clearKeyboardInterrupt() { t_keyboard_interrupt = false; }

void PythonErrorSlot::keep() {
  if (type_) return;  // the first one is what went wrong
  PyErr_Fetch(&type_, &value_, &trace_);
  PyErr_NormalizeException(&type_, &value_, &trace_);
}

void PythonErrorSlot::restore() {
  PyErr_Restore(type_, value_, trace_);
  type_ = value_ = trace_ = nullptr;
}

PythonErrorSlot::~PythonErrorSlot() {
  if (!type_) return;
  py::gil_scoped_acquire gil;
  Py_XDECREF(type_);
  Py_XDECREF(value_);
  Py_XDECREF(trace_);
}

std::string takePythonErrorText() {
  PyObject *type = nullptr, *value = nullptr, *trace = nullptr;
  PyErr_Fetch(&type, &value, &trace);
  PyErr_NormalizeException(&type, &value, &trace);
  std::string text;
  try {
    const py::object format = py::module_::import("traceback").attr("format_exception");
    const py::handle none = Py_None;
    for (const py::handle line : format(py::handle(type ? type : none), py::handle(value ? value : none),
                                        py::handle(trace ? trace : none))) {
      text += line.cast<std::string>();
    }
  } catch (const std::exception&) {
    PyErr_Clear();
    text = "(the traceback could not be formatted)";
  }
  Py_XDECREF(type);
  Py_XDECREF(value);
  Py_XDECREF(trace);
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

std::shared_ptr<const controllers::ControllerFactory> pythonControllerFactory(py::object controller,
                                                                               std::shared_ptr<PythonErrorSlot> errors,
                                                                               std::string& implements) {
  auto f = std::make_shared<controllers::ControllerFactory>();
  f->name = py::str(controller.attr("name")()).cast<std::string>();
  f->description = "a Python controller (" + py::str(py::type::of(controller).attr("__name__")).cast<std::string>() + ")";
  implements = py::str(controller.attr("implements")).cast<std::string>();
  for (const py::handle item : controller.attr("parameters")) {
    const py::object p = py::reinterpret_borrow<py::object>(item);
    const std::string key = p.attr("key").cast<std::string>(), unit = p.attr("unit").cast<std::string>(),
                      meaning = p.attr("meaning").cast<std::string>();
    const py::object d = p.attr("default");
    if (py::isinstance<py::str>(d)) {
      f->params.push_back(core::ParamSpec::text(key, d.cast<std::string>(), meaning));
    } else if (py::isinstance<py::float_>(d) || py::isinstance<py::int_>(d)) {
      f->params.push_back(core::ParamSpec::number(key, d.cast<double>(), unit, meaning));
    } else {
      f->params.push_back(core::ParamSpec::vector(key, d.cast<std::vector<double>>(), unit, meaning).anySize());
    }
    if (const std::string problem = core::specProblem(f->params.back()); !problem.empty()) {
      throw core::ConfigError("Python controller '" + f->name + "': its " + problem);
    }
  }
  // The object is shared by every run of this factory (the run, its reruns at dt/2 and dt/4): each
  // configures and resets it afresh. Released with the GIL held, by whoever drops the last copy.
  auto object = std::shared_ptr<py::object>(new py::object(std::move(controller)), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  f->make = [object, errors](const core::Task& task, const core::ParamSet& params) -> std::unique_ptr<core::Controller> {
    py::gil_scoped_acquire gil;
    return std::make_unique<PyController>(*object, std::make_shared<core::Task>(task), params, errors);
  };
  return f;
}

}  // namespace robosim::python
