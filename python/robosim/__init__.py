"""robosim from Python: run every exercise, get NumPy arrays back, write controllers in Python.

    import robosim
    robosim.scenarios()                      # the exercises: name, seed, robot, controller
    robosim.params("mass_pulley_pid")        # their parameters: key, default, unit, meaning, range
    r = robosim.run("mass_pulley_pid", set={"M": 1.5}, duration=1.0)
    r.status, r.values["poles"], r.log["theta"], [c["name"] for c in r.checks if c["pass"] is False]

A controller of one's own derives from robosim.Controller (help(robosim.Controller)) and runs inside
the exercise with robosim.run(name, controller=MyController()); the exercise's checks grade it by what
the plant did. Everything runs on robosim's C++ core (the same code as the scenario binaries): the
values and the log are those of `build/robosim NAME` with the same arguments.
"""

from collections import namedtuple

from ._robosim import CommandKind, ModelError, Model, Observation, Output, ParamError, Result, params, run, scenarios

__all__ = ["CommandKind", "Controller", "ModelError", "Model", "Observation", "Output", "Param", "ParamError", "Result",
           "params", "run", "scenarios"]

Param = namedtuple("Param", ["key", "default", "unit", "meaning"])
Param.__doc__ = """A parameter of a Python controller: key, default (a number, a list of numbers or a
string), unit and meaning, as a plug-in declares its ParamSpecs. Its value reaches the controller as
self.p[key] (after controller_set={...} and, with `implements`, the exercise's values)."""


class Controller:
    """The controller contract (core/controller.h) in Python. Derive from it and override compute();
    the rest has defaults. Every array handed in is a NumPy view onto robosim's own buffers, valid
    during the call only (copy what you keep: obs.q.copy()):

      name()              the controller's name (default: the class's)
      command_kind()      robosim.CommandKind.TORQUE (default) or JOINT_VELOCITY
      request()           {"frames": [...], "sensors": [...], "coriolis_products": bool}: what each
                          observation must carry (obs.frame(i), obs.sensors[i])
      state()             [(name, unit, meaning), ...]: the continuous state x, integrated by the
                          simulation's RK4 with the plant's
      signals()           [(name, unit, meaning), ...]: published values, logged as columns
      configure(model)    once per run: the controller model (model.nq, nv, dof_names, actuated) and the
                          exercise's task (model.joint_reference(t), point_reference(t), task_frame(t),
                          regressor(q, qd, v, a))
      reset(obs, x0)      at each trial's start: write x(0) into x0 (default zeros)
      compute(obs, x, out)  at every evaluation: write out.command (nv), out.state_dot (len(state())),
                          out.signals; obs.t, trial, q, qd, sensors, M, g, c, bias, frame(i)
      end_trial(obs, x)   at each trial's end (iterative schemes)

    Class attributes: `parameters` (robosim.Param entries, read as self.p[key]) and `implements` (a
    registered law this one re-implements, e.g. "pid": it then receives the exercise's values of its
    parameters and is graded by every check of the exercise's own law).

    A Python exception in reset(), compute() or end_trial() stops the run as a simulation failure
    (Result.status 'simulation_failed', the traceback in Result.error); one in configure() or the
    methods before it is raised by robosim.run.
    """

    parameters = []
    implements = ""

    def name(self):
        return type(self).__name__

    def command_kind(self):
        return CommandKind.TORQUE

    def request(self):
        return {}

    def state(self):
        return []

    def signals(self):
        return []

    def configure(self, model):
        pass

    def reset(self, obs, x0):
        x0[:] = 0

    def compute(self, obs, x, out):
        raise NotImplementedError(type(self).__name__ + ".compute(obs, x, out) is not written")

    def end_trial(self, obs, x):
        pass
