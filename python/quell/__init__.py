"""quell: active vibration control of flexible structures, from Python.

The C++ library of quell (state-space models, analysis, balanced reduction, LQR/LQG and
H-infinity control, signals, beam structures and their modal models) with python-control's names
and argument orders::

    import numpy as np, quell
    sys = quell.ss([[0, 1], [-4, -0.4]], [[0], [1]], [[1, 0]], 0)
    quell.norm(sys, "inf"), sys.poles()
    G = quell.freqresp(sys, np.logspace(-1, 1, 50))   # 50 x 1 x 1 complex

Every computation runs with the GIL released. Bad arguments raise quell.InvalidArgument (a
ValueError), unreadable files quell.FileError (an OSError), problems without the requested
solution quell.NumericalError (an ArithmeticError), all subclasses of quell.Error, with the
messages of the C++ library and the CLI.
"""

from __future__ import annotations

import numpy as _np

from . import _quell
from ._quell import (
    BalancedRealization,
    ClosedLoop,
    Error,
    FileError,
    HinfNorm,
    HinfResult,
    InvalidArgument,
    LqeResult,
    LqgDesign,
    LqrResult,
    NumericalError,
    ReductionResult,
    StateSpace,
    TimeResponse,
    append,
    augw,
    balreal,
    balred,
    c2d,
    close_loop,
    csd,
    dcgain,
    default_frequencies,
    diagonal_weight,
    feedback,
    gain,
    gram,
    hinfsyn,
    hsvd,
    impulse,
    initial,
    lft,
    load_model,
    lqe,
    lqg,
    lqr,
    makeweight,
    mixsyn,
    norm_h2,
    norm_hinf,
    parallel,
    poles,
    reduce,
    save_model,
    series,
    stability,
    step,
    tfestimate,
    weight_gain,
    weight_tf,
    welch,
)
from . import fem, modal, study
from . import codegen, hardware

__all__ = [
    "BalancedRealization", "ClosedLoop", "Error", "FileError", "HinfNorm", "HinfResult",
    "InvalidArgument", "LqeResult", "LqgDesign", "LqrResult", "NumericalError", "ReductionResult",
    "StateSpace", "TimeResponse", "append", "augw", "balreal", "balred", "bode", "c2d",
    "close_loop", "csd", "dcgain", "default_frequencies", "diagonal_weight", "feedback", "fem",
    "fir1", "freqresp", "gain", "gram", "hinfsyn", "hsvd", "impulse", "initial", "lft",
    "load_model", "lqe", "lqg", "lqr", "lsim", "makeweight", "mixsyn", "modal", "norm", "norm_h2",
    "norm_hinf", "parallel", "poles", "reduce", "save_model", "series", "sigma", "ss", "stability",
    "step", "tfestimate", "weight_gain", "weight_tf", "welch", "study",
    "codegen", "hardware",
]


def _matrix(value, rows: int | None, cols: int | None, name: str) -> _np.ndarray:
    """value as a 2-D float array, with python-control's shorthands: a scalar 0 is a zero matrix
    of the implied size, a scalar is 1 x 1, a 1-D array a row (or a column where rows/cols say
    so). Sizes are checked by StateSpace itself."""
    a = _np.asarray(value, dtype=float)
    if a.ndim == 0:
        if a == 0 and rows is not None and cols is not None:
            return _np.zeros((rows, cols))
        return a.reshape(1, 1)
    if a.ndim == 1:
        if cols == 1 and rows != 1 and a.size != 1:
            return a.reshape(-1, 1)
        return a.reshape(1, -1)
    if a.ndim != 2:
        raise InvalidArgument(f"ss: {name} must be a scalar, 1-D or 2-D array, got {a.ndim}-D")
    return a


def ss(A, B, C, D=0, dt: float = 0.0, *, inputs=None, outputs=None, states=None) -> StateSpace:
    """A StateSpace from A (n x n), B (n x m), C (p x n), D (p x m; a scalar 0: zero) and the
    sample time dt (0: continuous), as python-control's ss. inputs/outputs/states: optional
    signal names. Raises InvalidArgument naming the matrix with a wrong size or non-finite
    entry."""
    a = _matrix(A, None, None, "A")
    n = a.shape[0] if a.size else 0
    b = _matrix(B, n, 1, "B") if _np.ndim(B) == 1 and n > 1 else _matrix(B, None, None, "B")
    c = _matrix(C, None, n, "C")
    m = b.shape[1] if b.ndim == 2 else 0
    p = c.shape[0] if c.ndim == 2 else 0
    d = _matrix(D, p, m, "D")
    sys = StateSpace(a, b, c, d, float(dt))
    if inputs is not None or outputs is not None or states is not None:
        sys = sys.with_labels(inputs, outputs, states)
    return sys


def freqresp(sys: StateSpace, w) -> _np.ndarray:
    """G(jw) (discrete: G(exp(j w dt))), D included. For a scalar w [rad/s]: the complex p x m
    matrix; for an array of N frequencies: an N x p x m array. Raises InvalidArgument naming a
    negative or non-finite frequency, NumericalError at a pole."""
    scalar = _np.ndim(w) == 0
    response = _quell._freqresp(sys, _np.atleast_1d(_np.asarray(w, dtype=float)))
    return response[0] if scalar else response


def _by_channel(values: _np.ndarray, p: int, m: int) -> _np.ndarray:
    # The C++ layout (frequencies x p*m, column i + p*j) as N x p x m.
    return values.reshape(values.shape[0], m, p).transpose(0, 2, 1)


def bode(sys: StateSpace, w=None):
    """Bode data: (magnitude, phase_deg, w), magnitude and phase N x p x m (magnitude absolute,
    phase unwrapped along w), on w [rad/s] (None: default_frequencies(sys))."""
    grid = default_frequencies(sys) if w is None else _np.atleast_1d(_np.asarray(w, dtype=float))
    r = _quell._bode(sys, grid)
    p, m = sys.noutputs, sys.ninputs
    magnitude = 10.0 ** (_by_channel(r.magnitude_db, p, m) / 20.0)
    return magnitude, _by_channel(r.phase_deg, p, m), _np.array(r.w)


def sigma(sys: StateSpace, w=None):
    """Singular values of G(jw), descending: (sv, w) with sv N x min(p, m) (absolute, not dB),
    on w [rad/s] (None: default_frequencies(sys))."""
    grid = default_frequencies(sys) if w is None else _np.atleast_1d(_np.asarray(w, dtype=float))
    r = _quell._sigma(sys, grid)
    return _np.array(r.sv), _np.array(r.w)


def norm(sys: StateSpace, p=2, tol: float = 1e-10) -> float:
    """System norm as python-control's norm: p = 2 the H2 norm (inf for an unstable model or a
    continuous one with D != 0), p = 'inf' (or numpy.inf) the H-infinity norm to relative
    accuracy tol (inf for an unstable model). Raises InvalidArgument for another p."""
    if isinstance(p, str) and p.lower() == "inf" or (not isinstance(p, str) and p == _np.inf):
        return norm_hinf(sys, tol).value
    if not isinstance(p, str) and p == 2:
        return norm_h2(sys)
    raise InvalidArgument(f"norm: p must be 2 or 'inf', got {p!r}")


def lsim(sys: StateSpace, U, T, X0=None, hold: str = "zoh", return_x: bool = False):
    """Response to the input U on the time grid T (python-control's lsim(sys, U, T)): U is
    N x m (a 1-D array for one input), T N times, uniform to 1e-6 for a continuous model
    (spacing dt for a discrete one); X0 the initial state (None: zero); hold 'zoh' or 'foh'
    between samples. Returns a TimeResponse (t, y = response; y N x p, x N x n when return_x).
    Raises InvalidArgument for sizes, a non-uniform grid or a bad X0."""
    u = _np.asarray(U, dtype=float)
    if u.ndim == 1:
        u = u.reshape(-1, 1)
    return _quell.lsim(sys, u, _np.asarray(T, dtype=float), X0, hold, return_x)


def fir1(n: int, Wn, ftype: str = "low", window: str = "hamming", scale: bool = True):
    """MATLAB fir1: order-n window-method FIR filter with band edge(s) Wn (a number or a list,
    fractions of the Nyquist frequency); returns the coefficients b."""
    return _quell.fir1(n, _np.atleast_1d(_np.asarray(Wn, dtype=float)), ftype, window, scale)
