#!/usr/bin/env python3
"""Runs the derivation script of every scenario that has one (docs/derivations/NAME.py for a NAME of
scenarios/catalog.def) and prints one line per script.

    python3 docs/derivations/check_all.py        # one line each; a failing script's table in full
    python3 docs/derivations/check_all.py -v     # every script's table

Exit status 0 when every derived figure agrees with its test's value within the test's tolerance.
"""
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CATALOG = os.path.join(ROOT, "scenarios", "catalog.def")


def catalog_names():
    """The scenarios of scenarios/catalog.def, in the catalog's order."""
    names = []
    with open(CATALOG) as f:
        for line in f:
            m = re.match(r"ROBOSIM_SCENARIO\(([a-z0-9_]+),", line)
            if m:
                names.append(m.group(1))
    return names


def scripts():
    """(script, the test file whose numbers it derives) for every catalog scenario with a NAME.py here."""
    return [(name + ".py", "scenarios/%s/%s_test.cc" % (name, name))
            for name in catalog_names() if os.path.isfile(os.path.join(HERE, name + ".py"))]


def main():
    verbose = "-v" in sys.argv[1:]
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    failed = []
    t_all = time.time()
    found = scripts()
    for script, test in found:
        t0 = time.time()
        r = subprocess.run([sys.executable, os.path.join(HERE, script)], cwd=HERE, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        lines = r.stdout.strip().splitlines()
        summary = lines[-1] if lines else "(no output)"
        ok = r.returncode == 0
        print("%-4s %-26s %5.1f s  %s  [%s]" % ("pass" if ok else "FAIL", script, time.time() - t0, summary, test))
        if verbose or not ok:
            print("\n".join("      " + l for l in lines))
        if not ok:
            failed.append(script)
    print("%d of %d scripts pass (%.1f s)%s" % (len(found) - len(failed), len(found), time.time() - t_all,
                                               "" if not failed else "; failing: " + ", ".join(failed)))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
