"""quell's Python package against python-control 0.10 (+ slycot) on the same models, in one
process: binding overhead, lsim (60 states x 1e6 samples), freqresp (200 states x 1000
frequencies), balred (800-state modal model to 10 states, matched DC), lqr (200 states) and
hinfsyn on the thesis plants. Prints a Markdown table with the ratio python-control / quell.

    build/venv/bin/python bench/compare_python_control.py [--quick]

PYTHONPATH must reach the package (build/release/python, or an installed quell). Times are CPU
seconds of the process (time.process_time; one BLAS thread, so this is the computation's own time,
independent of the other load of a shared machine). Each quell time is the best of `repeats` runs;
python-control's long calls (seconds) are run once. `--only lqr` or `--only hinfsyn` runs one part.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import time
import warnings
from pathlib import Path

# One BLAS thread for both packages (set before numpy loads OpenBLAS): on a shared, loaded 2-core
# machine OpenBLAS's spinning worker threads make LAPACK calls up to 50x slower (measured: quell's
# lqr at 200 states 27.6 s with the default threads, 0.59 s with one).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import control  # noqa: E402
import quell  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def best_of(repeats: int, f):
    """(seconds, result) of the fastest of `repeats` calls of f."""
    best, result = np.inf, None
    for _ in range(repeats):
        start = time.process_time()
        result = f()
        best = min(best, time.process_time() - start)
    return best, result


def modal_model(n_modes: int, inputs: int, outputs: int, zeta: float = 5e-5, seed: int = 7,
                wmax: float = 5e4):
    """A lightly damped modal model (the thesis's kind): omega 1..wmax rad/s log-spaced, blocks
    [0 1; -w^2 -2 zeta w], random mode rows."""
    rng = np.random.default_rng(seed)
    omega = np.logspace(0, np.log10(wmax), n_modes)
    n = 2 * n_modes
    A = np.zeros((n, n))
    for k, w in enumerate(omega):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0.0, 1.0], [-w * w, -2 * zeta * w]]
    B = np.zeros((n, inputs))
    B[1::2, :] = rng.standard_normal((n_modes, inputs))
    C = np.zeros((outputs, n))
    C[:, 0::2] = rng.standard_normal((outputs, n_modes))
    return A, B, C, np.zeros((outputs, inputs))


def both(A, B, C, D):
    return quell.ss(A, B, C, D), control.ss(A, B, C, D)


class Table:
    def __init__(self):
        self.rows = []

    def add(self, name, t_quell, t_control, note=""):
        ratio = t_control / t_quell if np.isfinite(t_control) else np.nan
        self.rows.append((name, t_quell, t_control, ratio, note))
        shown = "fails" if not np.isfinite(t_control) else f"{t_control * 1e3:.3f} ms"
        print(f"{name}: quell {t_quell * 1e3:.3f} ms, python-control {shown}"
              + (f", ratio {ratio:.1f}" if np.isfinite(ratio) else "") + (f" ({note})" if note
                                                                           else ""), flush=True)

    def markdown(self):
        lines = ["| operation | quell | python-control | ratio (control / quell) | note |",
                 "|---|---|---|---|---|"]
        for name, tq, tc, ratio, note in self.rows:
            tc_text = "fails" if not np.isfinite(tc) else f"{tc * 1e3:.3g} ms"
            ratio_text = "—" if not np.isfinite(ratio) else f"{ratio:.1f}"
            lines.append(f"| {name} | {tq * 1e3:.3g} ms | {tc_text} | {ratio_text} | {note} |")
        return "\n".join(lines)


def bench_overhead(table: Table, repeats: int):
    q, c = both([[-1.0]], [[1.0]], [[1.0]], [[0.0]])
    calls = 10000
    tq, _ = best_of(repeats, lambda: [q.poles() for _ in range(calls)])
    tc, _ = best_of(repeats, lambda: [c.poles() for _ in range(calls)])
    table.add("trivial call: poles() of a 1-state model (per call)", tq / calls, tc / calls)
    A, B, C, D = modal_model(1, 1, 1)
    q, c = both(A, B, C, D)
    w = np.logspace(-1, 1, 10)
    calls = 1000
    tq, _ = best_of(repeats, lambda: [quell.freqresp(q, w) for _ in range(calls)])
    tc, _ = best_of(repeats, lambda: [c(1j * w) for _ in range(calls)])
    table.add("freqresp 2 states x 10 frequencies (per call)", tq / calls, tc / calls)


def bench_lsim(table: Table, repeats: int, samples: int):
    A, B, C, D = modal_model(30, 1, 1, zeta=0.01, wmax=1e4)
    q, c = both(A, B, C, D)
    T = np.arange(samples) * 1e-4
    U = np.random.default_rng(1).standard_normal(samples)
    # python-control interpolates U linearly between samples: the first-order hold.
    tq, rq = best_of(repeats, lambda: quell.lsim(q, U, T, hold="foh"))
    tc, rc = best_of(1, lambda: control.forced_response(c, T, U))
    diff = np.max(np.abs(rq.y[:, 0] - rc.outputs)) / np.max(np.abs(rc.outputs))
    table.add(f"lsim 60 states x {samples:.0e} samples", tq, tc, f"outputs differ by {diff:.1e}")


def bench_freqresp(table: Table, repeats: int):
    A, B, C, D = modal_model(100, 3, 1)
    q, c = both(A, B, C, D)
    w = np.logspace(-1, 5, 1000)
    tq, gq = best_of(repeats, lambda: quell.freqresp(q, w))
    tc, gc = best_of(1, lambda: c(1j * w))
    diff = np.max(np.abs(gq - np.moveaxis(gc, 2, 0)) / np.abs(np.moveaxis(gc, 2, 0)))
    table.add("freqresp 200 states x 1000 frequencies", tq, tc, f"max relative difference {diff:.1e}")


def bench_balred(table: Table, repeats: int):
    A, B, C, D = modal_model(400, 3, 1, zeta=0.02, wmax=1e4)
    q, c = both(A, B, C, D)
    tq, rq = best_of(repeats, lambda: quell.balred(q, 10, method="matchdc"))
    tc, rc = best_of(1, lambda: control.balred(c, 10, method="matchdc"))
    hq, hc = quell.hsvd(rq), quell.hsvd(quell.StateSpace.from_control(rc))
    table.add("balred 800 -> 10 states (matchdc)", tq, tc,
              f"reduced HSVs differ by {np.max(np.abs(hq - hc) / hc):.1e}")


def bench_lqr(table: Table, repeats: int):
    A, B, C, D = modal_model(100, 3, 1, zeta=0.01, wmax=1e3)
    q, c = both(A, B, C, D)
    Q = C.T @ C * 1e6 + 1e-6 * np.eye(200)
    R = np.eye(3)
    tq, rq = best_of(repeats, lambda: quell.lqr(q, Q, R))
    tc, rc = best_of(repeats, lambda: control.lqr(c, Q, R))
    diff = np.max(np.abs(rq.K - rc[0])) / np.max(np.abs(rc[0]))

    def residual(X):  # ||A'X + XA - X B R^-1 B' X + Q||_F / ||Q||_F
        res = A.T @ X + X @ A - X @ B @ np.linalg.solve(R, B.T @ X) + Q
        return np.linalg.norm(res) / np.linalg.norm(Q)

    table.add("lqr 200 states", tq, tc, f"gains differ by {diff:.1e}; CARE residual quell "
              f"{residual(rq.X):.1e}, python-control {residual(rc[1]):.1e}")


def thesis_plants():
    """The 2L2JM generalized plant of tests/cli/test_cli_hinf.cpp (41 states, a rigid mode; the
    same P as `quell ss` + `quell augw`, python/tests/test_against_cli.py) and the cantilever's
    mixed-sensitivity plant (tracking form, no rigid mode)."""
    table = quell.modal.read_table(ROOT / "examples/two_link/twolink_modes.csv")
    G = quell.modal.state_space(table, ["tau1=hinge_rot", "d=L6_disp:disturbance",
                                        "tau2=middle_rot"], ["tip=tip_disp"], zeta=5e-5).sys
    two_link = quell.augw(G, quell.makeweight(1000, 10, 0.1), quell.weight_gain(0.01), None,
                          sensor_noise=1e-3)
    G = quell.load_model(ROOT / "examples/cantilever/cantilever.json")
    cantilever = quell.augw(G, quell.makeweight(100, 50, 0.5), quell.weight_gain(0.1), None)
    return [("2L2JM, 41 states (rigid mode), nmeas 1, ncon 2", two_link, 1, 2),
            ("cantilever mixsyn, 41 states, nmeas 1, ncon 1", cantilever, 1, 1)]


def control_hinfsyn(P, nmeas, ncon, queue):
    """python-control's hinfsyn in a child process: (seconds, gamma) or the failure's text."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            start = time.process_time()
            gamma = control.hinfsyn(P, nmeas, ncon)[2]
            queue.put((time.process_time() - start, float(gamma)))
        except Exception as e:  # python-control's failure is the result
            queue.put(f"{type(e).__name__}: {str(e).splitlines()[0]}")


def bench_hinfsyn(table: Table, repeats: int, timeout: float):
    for name, P, nmeas, ncon in thesis_plants():
        tq, rq = best_of(repeats, lambda: quell.hinfsyn(P, nmeas, ncon))
        queue = multiprocessing.Queue()
        child = multiprocessing.Process(target=control_hinfsyn,
                                        args=(P.to_control(), nmeas, ncon, queue))
        child.start()
        child.join(timeout)
        if child.is_alive():
            child.terminate()
            tc, note = np.inf, f"python-control did not finish in {timeout:.0f} s"
        else:
            result = queue.get()
            if isinstance(result, str):
                tc, note = np.inf, f"python-control: {result}"
            else:
                tc = result[0]
                note = f"gamma quell {rq.gamma:.5g}, python-control {result[1]:.5g}"
        table.add(f"hinfsyn {name}", tq, tc, note)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="1e5 lsim samples, 1 repeat")
    parser.add_argument("--only", choices=["hinfsyn", "lqr"], help="run one part only")
    parser.add_argument("--hinfsyn-timeout", type=float, default=300.0,
                        help="seconds python-control's hinfsyn may take on one plant")
    args = parser.parse_args()
    repeats = 1 if args.quick else 3
    print(f"quell {quell.__file__}, python-control {control.__version__}, "
          f"slycot {__import__('slycot').__version__}, numpy {np.__version__}", flush=True)
    table = Table()
    if args.only is None:
        bench_overhead(table, repeats)
        bench_lsim(table, repeats, 100_000 if args.quick else 1_000_000)
        bench_freqresp(table, repeats)
        bench_balred(table, repeats)
    if args.only in (None, "lqr"):
        bench_lqr(table, repeats)
    if args.only in (None, "hinfsyn"):
        bench_hinfsyn(table, repeats, args.hinfsyn_timeout)
    print()
    print(table.markdown())


if __name__ == "__main__":
    sys.exit(main())
