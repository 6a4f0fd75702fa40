"""Controllers written in Python, run inside the exercises and graded by them: a re-implementation
of each exercise's law passes every check (own-law ones included: it declares `implements`), and
the same law with one mistake fails the checks that mistake breaks; failures inside the controller
are simulation failures, never crashes."""
import re

import numpy as np
import pytest

import robosim
import laws


def failed(r):
    return sorted(c["name"] for c in r.checks if c["pass"] is False)


def test_the_pid_of_mass_pulley_pid():
    good = robosim.run("mass_pulley_pid", controller=laws.Pid())
    assert good.status == "ok" and failed(good) == [], good.error
    assert good.summary["controller_source"] == "exercise"  # graded as the exercise's own law
    assert good.summary["python_controller"] == {"name": "py_pid", "class": "Pid", "implements": "pid"}
    assert not any(c.get("skipped") for c in good.checks)
    own = robosim.run("mass_pulley_pid")
    assert np.max(np.abs(good.log["theta"] - own.log["theta"])) < 1e-12
    half_kd = robosim.run("mass_pulley_pid", controller=laws.Pid(kd_factor=0.5))
    assert half_kd.status == "checks_failed"
    assert {"envelope_rate", "poles", "theta_max_dev", "theta_to_theta_d", "integral_force_to_gravity"} <= set(failed(half_kd))


def test_the_task_frame_linearization_of_rp_task_frame_fl():
    good = robosim.run("rp_task_frame_fl", controller=laws.TaskFrameFL())
    assert good.status == "ok" and failed(good) == [], good.error
    flipped = robosim.run("rp_task_frame_fl", controller=laws.TaskFrameFL(flip_sign=True))
    assert {"u0", "p_half", "e_task_max_dev"} <= set(failed(flipped))


def test_the_slotine_li_law_of_polar2r_adaptive():
    good = robosim.run("polar2r_adaptive", controller=laws.SlotineLi())
    assert good.status == "ok" and failed(good) == [], good.error
    assert good.values["estimate_error_final"] < 0.01
    wrong = robosim.run("polar2r_adaptive", controller=laws.SlotineLi(transposed=True))
    # The wrong adaptation law diverges; the rows up to there are still judged.
    assert wrong.status == "simulation_failed" and "diverged" in wrong.error
    assert {"tracking_converges", "lyapunov_max_increase"} <= set(failed(wrong))


def test_another_law_is_graded_by_what_any_law_must_do():
    class Gravity(robosim.Controller):  # holds the load up through the cable, and nothing else
        def compute(self, obs, x, out):
            out.command[:] = 0
            out.command[0] = obs.g[0] + obs.g[1]
    r = robosim.run("mass_pulley_pid", duration=2.0, controller=Gravity())
    assert r.summary["controller_source"] == "--controller"
    checks = {c["name"]: c for c in r.checks}
    assert checks["force_balances_gravity"]["pass"] is True
    assert checks["theta_reaches_theta_d"]["pass"] is False
    assert checks["poles"]["skipped"] and "does not describe Gravity" in checks["poles"]["reason"]


class Step(robosim.Controller):
    def compute(self, obs, x, out):
        out.command[:] = 0
        out.command[0] = 50 * (0.5 - obs.q[0]) - 10 * obs.qd[0]


def test_an_exception_in_compute_is_a_simulation_failure_with_its_traceback():
    class Fails(Step):
        def compute(self, obs, x, out):
            if obs.t > 0.25:
                raise ZeroDivisionError("the controller's own bug")
            super().compute(obs, x, out)
    r = robosim.run("mass_pulley_pid", duration=1.0, controller=Fails())
    assert r.status == "simulation_failed" and r.exit_code == 3
    assert "raised in compute()" in r.error and "Traceback" in r.error and "ZeroDivisionError: the controller's own bug" in r.error
    assert 0.24 < r.log["t"][-1] < 0.3  # the log up to the last step that completed


@pytest.mark.parametrize("method", ["reset", "end_trial"])
def test_an_exception_in_reset_or_end_trial_is_a_simulation_failure(method):
    def boom(self, *args):
        raise RuntimeError("boom in " + method)
    cls = type("Fails", (Step,), {method: boom})
    r = robosim.run("mass_pulley_pid", duration=0.2, controller=cls())
    assert r.status == "simulation_failed" and f"raised in {method}()" in r.error and "boom in " + method in r.error


def test_an_exception_in_configure_is_raised_by_run():
    class Fails(Step):
        def configure(self, model):
            raise KeyError("a model the controller did not expect")
    with pytest.raises(KeyError, match="did not expect"):
        robosim.run("mass_pulley_pid", duration=0.2, controller=Fails())


def test_a_wrong_sized_output_is_refused_with_its_size():
    class Wrong(Step):
        def compute(self, obs, x, out):
            out.command = np.zeros(3)
    r = robosim.run("mass_pulley_pid", duration=0.2, controller=Wrong())
    assert r.status == "simulation_failed"
    assert "out.command has 2 entries; got an array of shape (3)" in r.error


def test_the_views_are_robosims_buffers_and_read_only_where_they_must_be():
    seen = {}

    class Probe(Step):
        def compute(self, obs, x, out):
            if "q" not in seen:
                seen["q"] = obs.q
                seen["writeable"] = obs.q.flags.writeable
                seen["M"] = obs.M.copy()
                seen["obs"] = obs
                try:
                    obs.q[0] = 1.0
                except ValueError:
                    seen["refused"] = True
            super().compute(obs, x, out)
    r = robosim.run("mass_pulley_pid", duration=0.1, controller=Probe())
    assert r.status != "simulation_failed", r.error
    assert seen["writeable"] is False and seen["refused"] is True
    assert seen["M"].shape == (2, 2)
    with pytest.raises(ValueError, match="only valid inside"):
        seen["obs"].t  # a kept observation refuses to be read after the call


@pytest.mark.parametrize("name", ["a b,c", "", "1st", "theta"])
def test_a_signal_that_is_no_column_name_is_refused(name):
    class Named(Step):
        def signals(self):
            return [(name, "", "a signal")]
    with pytest.raises(robosim.ParamError, match="is not a column name|is already a column of the log"):
        robosim.run("mass_pulley_pid", duration=0.1, controller=Named())


def test_the_state_is_integrated_with_the_plant():
    class Clock(Step):  # x' = 1: x(t) = t exactly under RK4
        def state(self):
            return [("clock", "s", "time")]

        def compute(self, obs, x, out):
            super().compute(obs, x, out)
            out.state_dot[0] = 1.0
    r = robosim.run("mass_pulley_pid", duration=0.5, controller=Clock())
    assert np.max(np.abs(r.log["clock"] - r.log["t"])) < 1e-12


def test_a_law_that_implements_the_pid_without_its_signal_is_refused_naming_it():
    # Declares implements = "pid" but publishes only its error: the PID's own-law checks read its
    # integral action, so the run is refused before it starts, the signal named with its meaning.
    class PidWithoutIntegralSignal(laws.Pid):
        def signals(self):
            return [("e_" + x, "m", "error q_d - q") for x in self.model_joints()]

        def compute(self, obs, x, out):
            qd, _, _ = self.model.joint_reference(obs.t)
            for j, i in enumerate(self.dofs):
                out.command[i] = self.kp[j] * (qd[j] - obs.q[i])
    with pytest.raises(robosim.ParamError) as e:
        robosim.run("mass_pulley_pid", duration=0.1, controller=PidWithoutIntegralSignal())
    assert e.value.status == "bad_input"
    assert "'u_i_theta' (the PID's integral action KI z on theta [N]" in str(e.value), str(e.value)
    assert "publish it in signals()" in str(e.value)


def test_another_law_is_told_how_many_checks_do_not_apply_and_how_to_be_graded_as_the_law():
    class Hold(robosim.Controller):
        def compute(self, obs, x, out):
            out.command[:] = 0
    r = robosim.run("mass_pulley_pid", duration=0.5, controller=Hold())
    assert ("7 checks of the exercise's own law do not apply; declare implements = \"pid\" to be graded as it"
            in r.summary["notes"]), r.summary["notes"]


@pytest.mark.parametrize("key,default,message", [
    ("a b", 1.0, "parameter key 'a b' is not a name"),
    ("kp=1", 1.0, "parameter key 'kp=1' is not a name"),
    ("", 1.0, "parameter key '' is not a name"),
    ("kp", float("nan"), "parameter 'kp' has a default that is not finite"),
    ("kd", [1.0, float("inf")], "parameter 'kd' has a default that is not finite"),
])
def test_a_parameter_declared_wrong_is_refused_naming_it(key, default, message):
    """robosim.Param keys must be names --set could give, their defaults finite (issue 36, item 15)."""
    class Declared(robosim.Controller):
        parameters = [robosim.Param(key, default, "", "a gain")]

        def compute(self, obs, x, out):
            pass  # never called: the declaration is refused first

    with pytest.raises(robosim.ParamError, match=re.escape(message)):
        robosim.run("mass_pulley_pid", duration=0.1, controller=Declared())
