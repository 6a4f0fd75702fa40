#!/usr/bin/env python3
"""Runs every derivation script of this folder and prints one line per script.

    python3 docs/derivations/check_all.py        # one line each; a failing script's table in full
    python3 docs/derivations/check_all.py -v     # every script's table

Exit status 0 when every derived figure agrees with its test's value within the test's tolerance.
"""
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPTS = [  # script -> the test file whose numbers it derives
    ("planar3r_joint_range.py", "scenarios/planar3r_joint_range/planar3r_joint_range_test.cc"),
    ("planar3r_task_frame.py", "scenarios/planar3r_task_frame/planar3r_task_frame_test.cc"),
    ("planar2r_circle.py", "scenarios/planar2r_circle/planar2r_circle_test.cc"),
    ("rp_min_time.py", "scenarios/rp_min_time/rp_min_time_test.cc"),
    ("spatial4r_kinematics.py", "scenarios/spatial4r_kinematics/spatial4r_kinematics_test.cc"),
    ("nao_left_arm.py", "scenarios/nao_left_arm/nao_left_arm_test.cc"),
    ("ft_contact.py", "scenarios/ft_contact/ft_contact_test.cc"),
    ("elastic_joint_energy.py", "scenarios/elastic_joint_energy/elastic_joint_energy_test.cc"),
    ("task_priority_energy.py", "scenarios/task_priority_energy/task_priority_energy_test.cc"),
]


def main():
    verbose = "-v" in sys.argv[1:]
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    failed = []
    t_all = time.time()
    for script, test in SCRIPTS:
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
    print("%d of %d scripts pass (%.1f s)%s" % (len(SCRIPTS) - len(failed), len(SCRIPTS), time.time() - t_all,
                                               "" if not failed else "; failing: " + ", ".join(failed)))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
