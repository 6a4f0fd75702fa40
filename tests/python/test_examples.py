"""The Python examples (examples/python/) run as a user runs them and write their figures; the
notebook's cells run in order, and it is stored without outputs."""
import json
import pathlib
import subprocess
import sys

import matplotlib
import pytest

matplotlib.use("Agg")

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"


@pytest.mark.parametrize("script, says", [
    ("rp_task_frame_errors.py", "ok: largest deviation from the closed form"),
    ("pid_anti_windup.py", "pass  theta_reaches_theta_d"),
    ("adaptive_payloads.py", "m_p = 4.0 kg: ok"),
])
def test_each_example_runs_and_writes_its_figure(script, says, tmp_path):
    figure = tmp_path / "figure.png"
    done = subprocess.run([sys.executable, str(EXAMPLES / script), str(figure)], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert says in done.stdout, done.stdout
    assert figure.stat().st_size > 10000
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_notebook_runs_cell_by_cell_and_keeps_no_outputs():
    nb = json.loads((EXAMPLES / "robosim_step_by_step.ipynb").read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert code and all(c["outputs"] == [] and c["execution_count"] is None for c in code)
    scope = {}
    for c in code:
        exec(compile("".join(c["source"]), "notebook cell", "exec"), scope)
    assert scope["r"].status == "ok"
