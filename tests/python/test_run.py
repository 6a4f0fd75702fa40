"""robosim.run against the scenario binary: the same values, checks and log for the same arguments;
the output folder the binary writes; errors as Python exceptions; Ctrl-C; threads; no leaks."""
import concurrent.futures
import csv
import os
import re
import signal
import threading
import time

import numpy as np
import pytest

import robosim
from conftest import default_run, default_summary
import laws

NAMES = [s["name"] for s in robosim.scenarios()]


def test_the_catalog_and_its_parameters():
    s = {x["name"]: x for x in robosim.scenarios()}
    assert len(s) == 14
    assert s["mass_pulley_pid"]["controller"] == "pid"
    assert s["mass_pulley_pid"]["seed"] == "000 ex. 3"
    p = {x["key"]: x for x in robosim.params("mass_pulley_pid")}
    assert p["KP"]["unit"] == "N/m" and isinstance(p["KP"]["default"], float)
    assert p["M"]["range"] == "> 0" and p["q0"]["default"] == [0.0, 0.0]
    assert p["integrator"]["choices"] == ["rk4", "euler"]
    assert "KP" in robosim.run.__doc__ or "controller_set" in robosim.run.__doc__


@pytest.mark.parametrize("name", NAMES)
def test_every_scenario_gives_its_binarys_values(name):
    r = robosim.run(name)
    s = default_summary(name)
    assert r.summary["values"] == s["values"]
    assert r.summary["final"] == s["final"]
    assert [(c["name"], c["pass"], c.get("actual")) for c in r.checks] == [(c["name"], c["pass"], c.get("actual")) for c in s["checks"]]
    assert r.status == s["status"] == "ok"
    assert r.summary["steps"] == s["steps"]
    def numeric(v):
        return isinstance(v, (int, float)) or (isinstance(v, list) and len(v) > 0 and all(numeric(x) for x in v))
    for k, v in s["values"].items():  # floats, and arrays of numbers
        got = r.values[k]
        if isinstance(v, list) and numeric(v):
            assert isinstance(got, np.ndarray) and np.array_equal(got, np.asarray(v, float)), k
        elif isinstance(v, float):
            assert got == v, k


@pytest.mark.parametrize("name", ["mass_pulley_pid", "rp_task_frame_fl", "planar2r_circle"])
def test_the_log_is_the_binarys_bit_for_bit(name):
    r = robosim.run(name)
    with open(default_run(name) / "log.csv") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    assert set(header) == set(r.log)
    for i, col in enumerate(header):
        view = r.log[col]
        assert not view.flags.writeable and not view.flags.owndata, col  # a view of the run's own log
        assert np.array_equal(view, data[:, i]), col
    assert all(r.units.get(c) == u for c, u in default_summary(name)["units"].items())


def test_out_writes_what_the_binary_writes(tmp_path):
    out = tmp_path / "run"
    r = robosim.run("mass_pulley_pid", out=out)
    expected = sorted(os.listdir(default_run("mass_pulley_pid")))
    assert sorted(os.listdir(out)) == expected
    assert [f for f in expected if not f.startswith(".")] == ["log.csv", "summary.json"]
    import json
    written = json.load(open(out / "summary.json"))
    assert written["values"] == r.summary["values"] == default_summary("mass_pulley_pid")["values"]
    assert written["outputs"] == r.summary["outputs"]
    with_png = robosim.run("mass_pulley_pid", duration=1.0, render="png", out=tmp_path / "png")
    assert (tmp_path / "png" / "final.png").stat().st_size > 1000 and "final.png" in with_png.summary["outputs"]


def test_nothing_is_written_without_out(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    robosim.run("mass_pulley_pid", duration=0.5)
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("kwargs, error, message", [
    (dict(name="no_such"), robosim.ParamError, "unknown scenario"),
    (dict(name="mass_pulley_pid", set={"KX": 1}), robosim.ParamError, "unknown parameter 'KX'"),
    (dict(name="mass_pulley_pid", set={"KP": float("nan")}), robosim.ParamError, "KP"),
    (dict(name="mass_pulley_pid", set={"M": -1}), robosim.ParamError, "'M'"),
    (dict(name="mass_pulley_pid", duration=0.0105, dt=0.01), robosim.ParamError, "whole multiple of --dt"),
    (dict(name="mass_pulley_pid", render="png"), robosim.ParamError, "give out=FOLDER"),
    (dict(name="mass_pulley_pid", controller="no_such_law"), robosim.ParamError, "no_such_law"),
    (dict(name="mass_pulley_pid", set={"model": "models/rp_planar.xml"}), robosim.ModelError, "model has no body"),
])
def test_bad_input_is_a_python_exception_with_the_binarys_message(kwargs, error, message):
    with pytest.raises(error, match=re.escape(message)) as e:
        robosim.run(**kwargs)
    assert isinstance(e.value, ValueError)


def test_an_output_that_cannot_be_written_is_oserror(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the folder's parent should be")
    with pytest.raises(OSError, match="cannot create output folder .*: Not a directory"):
        robosim.run("mass_pulley_pid", duration=0.1, out=blocker / "run")


def test_ctrl_c_stops_the_run_with_the_log_up_to_there():
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    r = robosim.run("mass_pulley_pid", duration=600.0, dt=0.001)
    timer.join()
    assert r.status == "interrupted" and r.exit_code == 130, r.error
    assert "KeyboardInterrupt" in r.error
    assert time.monotonic() - start < 30
    assert 0 < len(r.log["t"]) < 600000
    assert np.all(np.isfinite(r.log["theta"]))


def test_ctrl_c_inside_a_python_controller_is_an_interruption_too():
    class Pid(robosim.Controller):
        def state(self):
            return [("z", "m s", "integral of the error")]

        def compute(self, obs, x, out):
            e = 0.5 - obs.q[0]
            out.command[0] = 80 * e - 10 * obs.qd[0] + 40 * x[0]
            out.state_dot[0] = e
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    r = robosim.run("mass_pulley_pid", duration=600.0, controller=Pid())
    timer.join()
    assert r.status == "interrupted" and r.exit_code == 130, r.error
    assert "KeyboardInterrupt" in r.error and "Traceback" not in r.error
    assert 0 < len(r.log["t"]) < 600000


@pytest.mark.parametrize("kwargs, message", [
    (dict(render="gif", out="x"), "render: 'gif' is not one of none, png, mp4, all"),
    (dict(duration="abc"), "duration: 'abc' is not a number of seconds"),
])
def test_arguments_robosim_refuses_by_name(kwargs, message):
    with pytest.raises(robosim.ParamError, match=re.escape(message)):
        robosim.run("mass_pulley_pid", **kwargs)


def test_threads_give_the_sequential_results():
    cases = [dict(name="mass_pulley_pid", set={"KP": kp}, duration=3.0) for kp in (40, 60, 80, 100)]
    cases.append(dict(name="mass_pulley_pid", duration=2.0, controller=laws.Pid()))
    sequential = [robosim.run(**c) for c in cases]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        parallel = list(pool.map(lambda c: robosim.run(**c), cases))
    for a, b in zip(sequential, parallel):
        assert a.summary["values"] == b.summary["values"]
        assert all(np.array_equal(a.log[k], b.log[k]) for k in a.log)


def test_a_decimal_comma_locale_in_the_host_changes_no_number(tmp_path):
    """A host that sets a decimal-comma locale (issue 36, item 12): robosim's numbers stay "1.5" inside
    robosim.run, the host keeps its locale after it, and a value no double holds is a ParamError."""
    import subprocess
    import sys
    # The German locale, built here (Debian's `locales`, which scripts/install-deps.sh installs).
    subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8", str(tmp_path / "de_DE.UTF-8")], check=True)
    script = """
import locale, robosim
locale.setlocale(locale.LC_ALL, "de_DE.UTF-8")
assert locale.localeconv()["decimal_point"] == ","
r = robosim.run("mass_pulley_pid", set={"M": 1.5, "q0": [0.25, 0.25]}, duration=1.0)
assert r.status != "bad_input", r.error
assert r.summary["params"]["M"] == 1.5, r.summary["params"]["M"]
assert locale.str(1.5) == "1,5", "the host's locale was not restored"
try:
    robosim.run("mass_pulley_pid", set={"M": 10**400}, duration=1.0)
    raise SystemExit("10**400 accepted")
except robosim.ParamError as e:
    assert "parameter 'M'" in str(e) and "too large for a double" in str(e), e
print("ok")
"""
    env = dict(os.environ, LOCPATH=str(tmp_path))
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stdout + done.stderr
