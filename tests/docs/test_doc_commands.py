"""Every command of a ```sh block in README.md and docs/**/*.md runs as written.

Each command (a line of the block; a line ending in a backslash goes on with the next) runs with bash
from the repository root and must exit as the documentation says: 0, unless its comment (after " #",
or on the comment lines below it) says "exit N". Only ```sh blocks are run: output, quoted commands and
files use ```text, ```console, ```bash, ```python. The commands write where they say (out/..., /tmp/...).

The environment is the caller's, with three additions: `python3` is the interpreter running this test
(the one with robosim's NumPy; ctest gives Debian's), Open MPI's consent to run as root (the suite runs
as root), and no .pyc files in the tree. Commands that cannot run inside the suite are in EXCLUDED, each
with the reason; an entry that no longer appears in the docs fails. A command shown in two places runs
once, where it first appears.
"""
import glob
import os
import re
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TIMEOUT_S = 180  # one command

OUTSIDE = ("needs an installed robosim and builds an outside project with cmake (tens of seconds); ctest's "
           "outside/install, outside/templates and tests/outside/ run these steps (tests/outside/outside_build.sh)")
EXCLUDED = {
    "bash scripts/robosim.sh run": "a set-up command: installs, builds, then runs every scenario with video (minutes)",
    "bash scripts/robosim.sh test": "a set-up command: installs, builds and runs the whole suite, this test included",
    "cmake --install build --prefix ~/robosim": "installs outside the repository; ctest's outside/install does it "
                                                "into build/outside/prefix",
    "~/robosim/bin/robosim-new controller my_pid my_pid": OUTSIDE,
    "cmake -S my_pid -B my_pid/build -DCMAKE_PREFIX_PATH=~/robosim && cmake --build my_pid/build": OUTSIDE,
    "~/robosim/bin/robosim mass_pulley_pid --controller my_pid/build/libmy_pid.so --check": OUTSIDE,
    "~/robosim/bin/robosim-new scenario my_drop my_drop": OUTSIDE,
    "cmake -S my_drop -B my_drop/build -DCMAKE_PREFIX_PATH=~/robosim && cmake --build my_drop/build": OUTSIDE,
    "my_drop/build/my_drop --check": OUTSIDE,
    "python3 docs/derivations/check_all.py": "runs every derivation script, which ctest's derivations/* run one by one "
                                             "(and docs/catalog_lists checks the scripts it finds against the catalog)",
    "PYTHONPATH=build/python python3 examples/python/pid_anti_windup.py /tmp/pid_anti_windup.png":
        "ctest's python/test_examples runs every example, this one included, and checks what it prints",
    "bash docs/sweeps/examples.sh": "four sweeps of 30 to 256 runs (3 min) that also rewrite the figures in "
                                    "docs/sweeps/",
}


def doc_files():
    return ["README.md"] + sorted(os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, "docs", "**", "*.md"),
                                                                              recursive=True))


def comment_of(line):
    """The comment of a shell line: the text after the first '#' that starts a word outside quotes."""
    quote = None
    for i, c in enumerate(line):
        if quote:
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or line[i - 1].isspace()):
            return line[i + 1:]
    return ""


def commands():
    """(file, line, command, comment) of every command in a ```sh block, in the documents' order."""
    found = []
    for doc in doc_files():
        with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
            lines = f.read().splitlines()
        in_sh = False
        pending = None  # [line, text, comment] of the command being read
        for number, line in enumerate(lines, 1):
            stripped = line.strip()
            if not in_sh:
                in_sh = stripped == "```sh"
                continue
            if stripped == "```":
                in_sh = False
                pending = None
                continue
            if pending and pending[1].endswith("\\"):  # a continued line
                pending[1] = pending[1][:-1].rstrip() + " " + stripped
                pending[2] += " " + comment_of(line)
                continue
            if not stripped:
                pending = None
                continue
            if stripped.startswith("#"):  # a comment line: goes with the command above it
                if pending:
                    pending[2] += " " + stripped[1:]
                continue
            pending = [number, stripped, comment_of(line)]
            found.append((doc, pending))
    return [(doc, p[0], p[1], p[2]) for doc, p in found]


def expected_exit(comment):
    codes = re.findall(r"\bexit (\d+)\b", comment)
    assert len(set(codes)) <= 1, f"the comment names several exit codes: {comment}"
    return int(codes[0]) if codes else 0


def without_comment(command):
    """The command as the shell runs it, its trailing comment dropped (for EXCLUDED's keys)."""
    comment = comment_of(command)
    return command[:len(command) - len(comment) - 1].rstrip() if comment else command


ALL = commands()
# A command shown in two places runs once, where it first appears.
FIRST = {}
for _doc, _line, _command, _ in ALL:
    FIRST.setdefault(_command, f"{_doc}:{_line}")


def test_every_exclusion_is_still_documented():
    documented = {without_comment(c) for _, _, c, _ in ALL}
    stale = [c for c in EXCLUDED if c not in documented]
    assert not stale, f"EXCLUDED names commands the docs no longer show: {stale}"


def environment():
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(os.path.realpath(sys.executable)) + os.pathsep + env.get("PATH", "")
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env.setdefault("MPLBACKEND", "Agg")
    if os.geteuid() == 0:
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


def skip_reason(doc, line, command):
    if FIRST[command] != f"{doc}:{line}":
        return f"the same command as {FIRST[command]}, run there"
    if without_comment(command) in EXCLUDED:
        return "excluded: " + EXCLUDED[without_comment(command)]
    # The commands say build/: they test that build folder (not, say, a sanitizer build's).
    binary_dir = os.environ.get("ROBOSIM_BINARY_DIR")
    if binary_dir and os.path.realpath(binary_dir) != os.path.realpath(os.path.join(ROOT, "build")):
        return f"the commands use build/, this suite's build is {binary_dir}"
    if not os.path.exists(os.path.join(ROOT, "build", "robosim")):
        return "no build/robosim: build first (bash scripts/robosim.sh test)"
    if "build/python" in command and os.environ.get("ROBOSIM_PYTHON_BUILT", "ON").upper() in ("OFF", "FALSE", "0"):
        return "the Python module is not built (pybind11-dev, python3-numpy)"
    return None


@pytest.mark.parametrize("doc,line,command,comment", ALL, ids=[f"{d}:{n}" for d, n, _, _ in ALL])
def test_command_runs_as_documented(doc, line, command, comment):
    reason = skip_reason(doc, line, command)
    if reason:
        pytest.skip(reason)
    want = expected_exit(comment)
    try:
        r = subprocess.run(["bash", "-c", command], cwd=ROOT, env=environment(), stdin=subprocess.DEVNULL,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{doc}:{line}: still running after {TIMEOUT_S} s: {command}")
    tail = "\n".join(r.stdout.splitlines()[-15:])
    assert r.returncode == want, f"{doc}:{line}: exit {r.returncode}, the docs say {want}: {command}\n{tail}"
