"""The GIL is released while quell computes: a second Python thread makes progress during a long
call. Oracle: the other thread's own clock readings; with the GIL held it could run at most for
a few of Python's switch intervals (5 ms) of the call, never through it. The check does not
depend on the load of the machine (the thread need not run fast, only run)."""

import sys
import threading
import time

import numpy as np

import quell

# The call must last long enough that "ran through it" cannot be a few switch intervals.
kMinimumCallSeconds = 0.2
# With the GIL held, the counting thread stops for the whole call: one gap between its readings
# as long as the call. Released, its gaps are the scheduler's (milliseconds, tens under load).
kLongestGapFraction = 0.5


def simulation(samples):
    n = 60
    rng = np.random.default_rng(1)
    omega = np.logspace(1, 3, n // 2)
    A = np.zeros((n, n))
    for k, w in enumerate(omega):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0, 1], [-w * w, -0.01 * w]]
    sys_ = quell.ss(A, rng.standard_normal((n, 1)), rng.standard_normal((1, n)), 0)
    T = np.arange(samples) * 1e-4
    U = rng.standard_normal((samples, 1))
    return lambda: quell.lsim(sys_, U, T)


def long_simulation():
    """A simulation sized from a timed short one to last about 2.5 x kMinimumCallSeconds on this
    machine (lsim's speed changes with its threads and with quell's versions)."""
    probe_samples = 200_000
    probe = simulation(probe_samples)
    start = time.perf_counter()
    probe()
    seconds = max(time.perf_counter() - start, 1e-3)
    scale = 2.5 * kMinimumCallSeconds / seconds
    return simulation(int(probe_samples * min(max(scale, 1.0), 200.0)))


def test_another_thread_runs_while_quell_computes():
    call = long_simulation()
    interval = {}

    def worker():
        interval["start"] = time.perf_counter()
        call()
        interval["end"] = time.perf_counter()

    readings = []
    thread = threading.Thread(target=worker)
    thread.start()
    while thread.is_alive():
        readings.append(time.perf_counter())
    thread.join()
    start, end = interval["start"], interval["end"]
    assert end - start >= kMinimumCallSeconds, "make the call longer"
    inside = [start] + [t for t in readings if start < t < end] + [end]
    longest_gap = max(b - a for a, b in zip(inside, inside[1:]))
    assert longest_gap < kLongestGapFraction * (end - start), (longest_gap, end - start,
                                                               sys.getswitchinterval())
