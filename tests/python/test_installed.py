"""`cmake --install` puts the package where the system's python3 looks for a prefix's packages, and
the installed module runs an exercise from the installed models (the ctest fixture outside_prefix
installs the build into build/outside/prefix)."""
import os
import pathlib
import subprocess
import sys

from conftest import BUILD

PREFIX = BUILD / "outside" / "prefix"
SITE = f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"


def test_the_install_folder_is_where_debians_python_looks():
    # Debian's python3 searches <prefix>/lib/python3.X/dist-packages for /usr/local (site.py).
    import site
    assert f"/usr/local/{SITE}" in site.getsitepackages(prefixes=["/usr/local"])


def test_the_installed_module_runs_an_exercise_from_the_installed_models(tmp_path):
    package = PREFIX / SITE / "robosim"
    assert (package / "__init__.py").exists(), f"{package} is not installed"
    env = dict(os.environ, PYTHONPATH=str(PREFIX / SITE))
    code = ("import robosim, json; r = robosim.run('mass_pulley_pid', duration=0.5); "
            "print(robosim.__file__); print(r.summary['model_file'])")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    module_file, model_file = done.stdout.split()
    assert pathlib.Path(module_file).resolve().is_relative_to(PREFIX.resolve())
    assert pathlib.Path(model_file).resolve().is_relative_to(PREFIX.resolve()), "the installed models, not the source tree's"
