"""An exercise built outside the tree (tests/plugins/exercise_drop.cc, a shared library with
ROBOSIM_EXERCISE_PLUGIN, built against the installed robosim by the fixture outside/plugins) is first
class at every door: run by robosim, swept by the sweep tool, run by robosim.run and put in the report
— and its model, beside the library, is found the same from any working directory, while a file of the
same name in the working directory is never read."""
import json
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

from conftest import BUILD

ROBOSIM = BUILD / "robosim"
SWEEP = BUILD / "tools" / "sweep"
REPORT = BUILD / "tools" / "report"
LIBRARY = BUILD / "outside" / "plugins" / "libexercise_drop.so"

# Fields that differ between two runs of the same thing: wall times.
VOLATILE = {"timing", "wall_s"}


def stable(summary):
    return {k: v for k, v in summary.items() if k not in VOLATILE}


@pytest.fixture(scope="module")
def library():
    if not LIBRARY.exists():
        pytest.skip(f"{LIBRARY} is built by the ctest fixture outside/plugins")
    return LIBRARY


@pytest.fixture(scope="module")
def places(tmp_path_factory):
    """Three working directories: /, a home folder, the build folder. The home folder holds a broken
    models/drop.xml: were the working directory searched, the run there would fail."""
    home = tmp_path_factory.mktemp("home")
    (home / "models").mkdir()
    (home / "models" / "drop.xml").write_text("<mujoco><not a model")
    return {"root": pathlib.Path("/"), "home": home, "build": BUILD}


def run_binary(library, cwd, out, *extra):
    done = subprocess.run([str(ROBOSIM), str(library), "--quiet", "--check", "--render", "png", "--out", str(out), *extra],
                          capture_output=True, text=True, cwd=cwd, env=dict(os.environ, HOME=str(cwd)), timeout=300)
    assert done.returncode == 0, done.stderr
    return done


def test_the_binary_gives_identical_outputs_from_three_working_directories(library, places, tmp_path):
    summaries, logs = {}, {}
    for where, cwd in places.items():
        out = tmp_path / where
        run_binary(library, cwd, out)
        summary = json.loads((out / "summary.json").read_text())
        assert summary["status"] == "ok"
        assert summary["scenario"] == "exercise_drop"
        assert summary["exercise_plugin"]["file"] == str(library.resolve())
        assert len(summary["exercise_plugin"]["sha256"]) == 64
        # The model beside the library, by its absolute path.
        assert summary["params"]["model"] == str(library.parent / "models" / "drop.xml")
        for f in ("log.csv", "final.png", "plots/z.png", "report.html"):
            assert (out / f).stat().st_size > 0, f
        summaries[where] = stable(summary)
        logs[where] = (out / "log.csv").read_bytes()
    assert summaries["root"] == summaries["home"] == summaries["build"]
    assert logs["root"] == logs["home"] == logs["build"]
    # The check is the closed form's: z(0.4 s) = -g0 t^2 / 2.
    z_end = summaries["root"]["values"]["z_end"]
    assert abs(z_end - (-9.81 * 0.4 ** 2 / 2)) < 1e-9


def test_a_setting_changes_what_the_plugin_computes(library, tmp_path):
    run_binary(library, tmp_path, tmp_path / "moon", "--set", "g0=1.62")
    summary = json.loads((tmp_path / "moon" / "summary.json").read_text())
    assert abs(summary["values"]["z_end"] - (-1.62 * 0.4 ** 2 / 2)) < 1e-9


def test_the_sweep_runs_it_from_three_working_directories(library, places, tmp_path):
    tables = {}
    for where, cwd in places.items():
        out = tmp_path / where
        done = subprocess.run([str(SWEEP), str(library), "--grid", "g0=1:9:3", "--quiet", "--check", "--out", str(out)],
                              capture_output=True, text=True, cwd=cwd, timeout=300)
        assert done.returncode == 0, done.stderr
        lines = (out / "sweep.csv").read_text().splitlines()
        header = lines[0].split(",")
        rows = [dict(zip(header, line.split(","))) for line in lines[1:]]
        assert [r["status"] for r in rows] == ["ok", "ok", "ok"]
        for r in rows:
            assert abs(float(r["z_end"]) + float(r["g0"]) * 0.4 ** 2 / 2) < 1e-9
        tables[where] = [{k: v for k, v in r.items() if k != "wall_s"} for r in rows]
        assert json.loads((out / "sweep.json").read_text())["scenario"] == "exercise_drop"
    assert tables["root"] == tables["home"] == tables["build"]


def test_robosim_run_runs_it_from_three_working_directories(library, places, tmp_path):
    script = ("import json, sys, robosim\n"
              "r = robosim.run(sys.argv[1], set={'g0': 2.0})\n"
              "print(json.dumps({'status': r.status, 'z_end': r.values['z_end'], 'rows': len(r.log['z'])}))\n")
    results = {}
    for where, cwd in places.items():
        done = subprocess.run([sys.executable, "-c", script, str(library)], capture_output=True, text=True, cwd=cwd,
                              env=dict(os.environ, PYTHONPATH=str(BUILD / "python")), timeout=300)
        assert done.returncode == 0, done.stderr
        results[where] = json.loads(done.stdout.strip().splitlines()[-1])
    assert results["root"] == results["home"] == results["build"]
    assert results["root"]["status"] == "ok"
    assert abs(results["root"]["z_end"] + 2.0 * 0.4 ** 2 / 2) < 1e-9


def test_the_report_shows_it_beside_a_catalog_scenario(library, tmp_path):
    run_binary(library, tmp_path, tmp_path / "runs" / "exercise_drop")
    shutil.copytree(BUILD / "scenario_defaults" / "mass_pulley_pid", tmp_path / "runs" / "mass_pulley_pid")
    done = subprocess.run([str(REPORT), str(tmp_path / "runs")], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    page = (tmp_path / "runs" / "index.html").read_text()
    assert "exercise_drop" in page and "mass_pulley_pid" in page
    assert "z_end" in page


def test_a_bad_exercise_plugin_is_exit_two_and_named(tmp_path):
    for path, says in ((tmp_path / "libnone.so", "not found"),
                       (BUILD / "outside" / "plugins" / "libmy_pid.so", "controller plug-in"),
                       (BUILD / "outside" / "plugins" / "libexercise_drop_misspelt_read.so", "z_cff")):
        if "outside" in str(path) and not path.exists():
            continue
        done = subprocess.run([str(ROBOSIM), str(path), "--out", str(tmp_path / "o")], capture_output=True, text=True,
                              timeout=60)
        assert done.returncode == 2, done.stderr
        assert says in done.stderr, done.stderr
        assert not (tmp_path / "o" / "summary.json").exists()
