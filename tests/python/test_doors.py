"""One run pipeline behind every door (app/run_pipeline.h, app/run_status.h): each input of the table,
bad or not, run through the scenario binary, a sweep of one point and robosim.run, comes to the same
status at each door — the binary's summary.json status (or, where it wrote none, the status its exit
code stands for), the sweep row's status (or the sweep's refusal), and robosim.run's Result.status or
its exception's .status."""
import json
import os
import pathlib
import signal
import subprocess
import sys
import textwrap

import pytest

from conftest import BUILD

ROBOSIM = BUILD / "robosim"
SWEEP = BUILD / "tools" / "sweep"
PLUGINS = BUILD / "outside" / "plugins"
SOURCE = pathlib.Path(__file__).resolve().parents[2]

# The status each exit code stands for where a door wrote no summary (a refusal, an output failure).
EXIT_STATUS = {2: "bad_input", 4: "output_failed"}


class Case:
    """One input: the scenario, the value of one key (the binary's --set, the sweep's one-point --grid,
    robosim.run's set=), settings every door gets the same way, and the status every door must give."""

    def __init__(self, name, scenario, key, value, expected, sets=None, duration=None, dt=None, controller=None,
                 controller_set=None, out=None, interrupt=False):
        self.name, self.scenario, self.key, self.value, self.expected = name, scenario, key, value, expected
        self.sets = sets or {}
        self.duration, self.dt, self.controller, self.controller_set = duration, dt, controller, controller_set
        self.out, self.interrupt = out, interrupt

    def __repr__(self):
        return self.name

    def options(self):
        """What the binary and the sweep take the same way."""
        args = []
        for k, v in self.sets.items():
            args += ["--set", f"{k}={v}"]
        if self.duration is not None:
            args += ["--duration", str(self.duration)]
        if self.dt is not None:
            args += ["--dt", str(self.dt)]
        if self.controller is not None:
            args += ["--controller", self.controller]
        for k, v in (self.controller_set or {}).items():
            args += ["--controller-set", f"{k}={v}"]
        return args


def plugin(name):
    return str(PLUGINS / f"lib{name}.so")


CASES = [
    Case("ok", "rp_task_frame_fl", "kp_t", "16", "ok"),
    Case("checks_failed", "rp_task_frame_fl", "kp_t", "16", "checks_failed", controller="computed_torque"),
    Case("incomplete", "mass_pulley_pid", "KP", "60", "incomplete", duration=6),
    Case("unknown_key", "mass_pulley_pid", "KPP", "60", "bad_input"),
    Case("out_of_range", "mass_pulley_pid", "M", "-1", "bad_input"),
    Case("not_a_number", "mass_pulley_pid", "KP", "abc", "bad_input"),
    Case("not_finite", "mass_pulley_pid", "KP", "nan", "bad_input"),
    Case("vector_length", "mass_pulley_pid", "KP", "60", "bad_input", sets={"q0": "1,2,3"}),
    Case("unknown_choice", "mass_pulley_pid", "KP", "60", "bad_input", sets={"integrator": "rk5"}),
    Case("missing_model", "mass_pulley_pid", "KP", "60", "bad_input", sets={"model": "/nonexistent/plant.xml"}),
    Case("model_is_a_folder", "mass_pulley_pid", "KP", "60", "bad_input", sets={"model": "/tmp"}),
    Case("model_does_not_fit", "mass_pulley_pid", "KP", "60", "bad_input", sets={"model": "models/planar2r.xml"}),
    Case("negative_duration", "mass_pulley_pid", "KP", "60", "bad_input", duration=-1),
    Case("step_not_dividing", "mass_pulley_pid", "KP", "60", "bad_input", duration=1, dt=0.0007),
    Case("unknown_controller", "mass_pulley_pid", "KP", "60", "bad_input", controller="no_such_law"),
    Case("bad_plugin_file", "mass_pulley_pid", "KP", "60", "bad_input", controller=str(SOURCE / "README.md")),
    Case("wrong_abi_plugin", "mass_pulley_pid", "KP", "60", "bad_input", controller=plugin("wrong_abi")),
    Case("unknown_controller_key", "mass_pulley_pid", "KP", "60", "bad_input", controller_set={"kq": "1"}),
    Case("divergence", "elastic_joint_energy", "mu", "1e-3", "simulation_failed", sets={"dls_speed": "0.05"}),
    Case("unwritable_out", "mass_pulley_pid", "KP", "60", "bad_input", duration=1, out="/dev/null/out"),
    Case("sigint", "mass_pulley_pid", "KP", "60", "interrupted", duration=600, interrupt=True),
    Case("unknown_scenario", "no_such_exercise", "KP", "60", "bad_input"),
    Case("exercise_plugin", plugin("exercise_drop"), "g0", "9.81", "ok"),
    Case("misspelt_column", plugin("exercise_drop_misspelt_read"), "g0", "9.81", "bad_input"),
    Case("exercise_plugin_missing", "/nonexistent/libexercise.so", "g0", "9.81", "bad_input"),
    Case("controller_plugin_as_exercise", plugin("my_pid"), "g0", "9.81", "bad_input"),
]


# SIGINT this long after the start: the 600 s run is still simulating then at every door (the binary and
# the sweep start in tens of milliseconds; Python's timer starts after the import).
INTERRUPT_AFTER_S = 0.5


def interrupted_after(cmd, seconds, **kw):
    """Runs cmd, sends it SIGINT once it has simulated for `seconds`, returns the CompletedProcess."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    try:
        out, err = p.communicate(timeout=seconds)
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    return subprocess.CompletedProcess(cmd, p.returncode, out, err)


def binary_status(case, tmp):
    out = pathlib.Path(case.out or tmp / "binary")
    cmd = [str(ROBOSIM), case.scenario, "--quiet", "--render", "none", "--out", str(out),
           "--set", f"{case.key}={case.value}"] + case.options()
    done = interrupted_after(cmd, INTERRUPT_AFTER_S, cwd=SOURCE) if case.interrupt else subprocess.run(
        cmd, capture_output=True, text=True, cwd=SOURCE, timeout=120)
    summary = out / "summary.json"
    if case.out is None and summary.exists():
        status = json.loads(summary.read_text())["status"]
    else:
        status = EXIT_STATUS.get(done.returncode, f"exit {done.returncode}")
    return status, done


def sweep_status(case, tmp):
    out = pathlib.Path(case.out or tmp / "sweep")
    cmd = [str(SWEEP), case.scenario, "--quiet", "--out", str(out), "--grid", f"{case.key}={case.value}"] + case.options()
    if case.interrupt:
        done = interrupted_after(cmd, INTERRUPT_AFTER_S, cwd=SOURCE)
        # An interrupted run is no row (--resume runs it again): the sweep says so by its exit code.
        return ("interrupted" if done.returncode == 128 + signal.SIGINT else f"exit {done.returncode}"), done
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=SOURCE, timeout=120)
    table = out / "sweep.csv"
    if done.returncode == 0 and table.exists():
        lines = table.read_text().splitlines()
        header = lines[0].split(",")
        return lines[1].split(",")[header.index("status")], done
    return EXIT_STATUS.get(done.returncode, f"exit {done.returncode}"), done


PYTHON_RUN = textwrap.dedent("""
    import json, os, signal, sys, threading
    import robosim
    case = json.loads(sys.argv[1])
    if case["interrupt"]:
        threading.Timer(case["interrupt_after_s"], lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    kw = dict(set={**case["sets"], case["key"]: case["value"]})
    for k in ("duration", "dt", "controller", "controller_set", "out"):
        if case[k] is not None:
            kw[k] = case[k]
    try:
        r = robosim.run(case["scenario"], **kw)
        print(json.dumps({"status": r.status}))
    except (robosim.ParamError, robosim.ModelError, OSError) as e:
        print(json.dumps({"status": getattr(e, "status", "no status"), "error": type(e).__name__ + ": " + str(e)}))
""")


def python_status(case, tmp):
    spec = {k: getattr(case, k) for k in ("scenario", "key", "value", "sets", "duration", "dt", "controller",
                                          "controller_set", "out", "interrupt")}
    spec["interrupt_after_s"] = INTERRUPT_AFTER_S
    if spec["out"] is None:
        spec["out"] = str(tmp / "python")
    env = dict(os.environ, PYTHONPATH=str(BUILD / "python"))
    done = subprocess.run([sys.executable, "-c", PYTHON_RUN, json.dumps(spec)], capture_output=True, text=True,
                          cwd=SOURCE, env=env, timeout=120)
    try:
        return json.loads(done.stdout.strip().splitlines()[-1])["status"], done
    except (IndexError, ValueError):
        return f"exit {done.returncode}", done


def test_the_table_has_at_least_twenty_inputs_and_every_status():
    assert len(CASES) >= 20
    assert {c.expected for c in CASES} >= {"ok", "checks_failed", "incomplete", "bad_input", "simulation_failed",
                                            "interrupted"}


@pytest.mark.parametrize("case", CASES, ids=repr)
def test_every_door_gives_the_same_status(case, tmp_path):
    if "outside" in case.scenario + (case.controller or "") and not PLUGINS.exists():
        pytest.skip("the plug-ins are built by the ctest fixture outside/plugins")
    statuses = {}
    for door, run in (("binary", binary_status), ("sweep", sweep_status), ("python", python_status)):
        statuses[door], done = run(case, tmp_path)
        assert statuses[door] == case.expected, f"{door}: {statuses[door]}\n{done.stdout}\n{done.stderr}"
    assert len(set(statuses.values())) == 1, statuses
