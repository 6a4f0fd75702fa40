"""No reference leaks: 3 000 runs of a tiny exercise from Python leave the Python heap and the
number of live objects where they were. 2 800 measured runs are enough: one leaked object a run (the
smallest leak, 16 bytes or more) would grow the object count by 2 800 and the heap by 44 KB or more
on top of the 32-36 KB that the runs' lines hold whatever their number (measured over 1 000 and 3 000
runs: caches that fill once), against the 50 objects and 64 KB allowed."""
import gc
import tracemalloc

import robosim
import laws


def test_no_references_leak_over_3000_runs():
    # A tiny exercise (one millisecond of mass_pulley_pid), alternately with a C++ law and a Python
    # one (every 50th run the exercise's own PID, re-implemented in Python, with the reruns at dt/2
    # and dt/4 its checks make): the Python heap and the number of live objects stay flat.
    class Hold(robosim.Controller):
        def compute(self, obs, x, out):
            out.command[0] = 0.0
    python_law, own_law = Hold(), laws.Pid()

    def runs(n):
        for i in range(n):
            controller = own_law if i % 50 == 0 else python_law if i % 2 else "computed_torque"
            r = robosim.run("mass_pulley_pid", duration=0.001, controller=controller)
            assert r.log["theta"].size == 2
        gc.collect()

    runs(200)  # caches, interned strings, the first imports
    objects_before = len(gc.get_objects())
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    runs(2800)
    after = tracemalloc.take_snapshot()
    tracemalloc.stop()
    grown = sum(s.size_diff for s in after.compare_to(before, "filename"))
    del before, after
    gc.collect()
    objects_after = len(gc.get_objects())
    assert grown < 64 * 1024, f"the Python heap grew by {grown} bytes over 2800 runs"
    assert objects_after - objects_before < 50, (objects_before, objects_after)
