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
    close_loop,
    csd,
    dcgain,
    default_frequencies,
    diagonal_weight,
    feedback,
    gain,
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
# The control toolbox of issue 18 (python/src/toolbox_*.cpp).
from ._quell import (
    DampTable,
    DescriptorSystem,
    DiskMargin,
    H2Result,
    LyapunovSolution,
    Margin,
    MimoDiskMargins,
    PlaceResult,
    RankedMatrix,
    StabilityMargins,
    SylvesterSolution,
    UnstableBalred,
    WeightedBalred,
    allmargin,
    balred_unstable,
    d2c,
    d2d,
    damp,
    diskmargin,
    h2syn,
    margin,
    minreal,
    thiran,
    weighted_balred,
    zero,
    zeros,
)
# Robust analysis (issue 19) and identification (issue 22): python/src/robust.cpp,
# identification.cpp, with MATLAB's names.
from ._quell import (
    AffineParameter,
    EraResult,
    GainDistribution,
    IdentifiedMode,
    IdentifiedModel,
    MonteCarloResult,
    MusynIteration,
    MusynResult,
    MussvFrequencyResult,
    MussvResult,
    PhysicalRobustStability,
    RobustStabilityMargin,
    SelectedMode,
    StabilizationDiagram,
    StabilizationOrder,
    StabilizationPole,
    UncertainModel,
    UncertainParameter,
    VectorFittingResult,
    WorstCaseGain,
    actuator_gain,
    era,
    era_stabilization_diagram,
    instantiate,
    lumped_mass,
    modal_parameters,
    monte_carlo,
    musyn,
    mussv,
    mussv_frequency,
    n4sid,
    robstab,
    robstab_plant,
    spring,
    stabilization_diagram,
    uncertain_second_order,
    ureal,
    ureal_percent,
    usample,
    wcgain,
)
from ._quell import LoopDelay, add_loop_delay
from ._quell import CoverPlant, UncertaintyCover, cover_plant, ucover
# Uncertain model arrays (issue 19): robstab_plant, wcgain and monte_carlo take them too.
from ._quell import (
    ArrayMonteCarloResult,
    ArrayRobustStability,
    ArrayWorstCaseGain,
    MemberRobustStability,
    MemberWorstCaseGain,
    UncertainModelArray,
    model_array,
    plant_array,
)
from . import fem, modal, study
from . import codegen, hardware
from . import schedule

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
__all__ += ["schedule"]
__all__ += [
    "DampTable", "DescriptorSystem", "DiskMargin", "H2Result", "LyapunovSolution", "Margin",
    "MimoDiskMargins", "PlaceResult", "RankedMatrix", "StabilityMargins", "SylvesterSolution",
    "UnstableBalred", "WeightedBalred", "allmargin", "balred_unstable", "ctrb", "d2c", "d2d",
    "damp", "diskmargin", "dlyap", "dss", "h2syn", "initial_response", "lyap", "margin", "minreal",
    "obsv", "place", "thiran", "weighted_balred", "zero", "zeros",
]
__all__ += [
    "AffineParameter", "EraResult", "GainDistribution", "IdentifiedMode", "IdentifiedModel",
    "MonteCarloResult", "MusynIteration", "MusynResult", "MussvFrequencyResult", "MussvResult",
    "PhysicalRobustStability", "RobustStabilityMargin", "SelectedMode", "StabilizationDiagram",
    "StabilizationOrder", "StabilizationPole", "UncertainModel", "UncertainParameter",
    "VectorFittingResult", "WorstCaseGain", "era", "era_stabilization_diagram", "instantiate",
    "lumped_mass",
    "modal_parameters", "monte_carlo", "musyn", "mussv", "mussv_frequency", "n4sid", "robstab",
    "robstab_plant", "spring", "stabilization_diagram", "uncertain_second_order", "ureal",
    "ureal_percent", "usample", "vector_fitting", "wcgain",
]
__all__ += ["LoopDelay", "actuator_gain", "add_loop_delay"]
__all__ += ["CoverPlant", "UncertaintyCover", "cover_plant", "ucover"]
__all__ += [
    "ArrayMonteCarloResult", "ArrayRobustStability", "ArrayWorstCaseGain", "MemberRobustStability",
    "MemberWorstCaseGain", "UncertainModelArray", "model_array", "plant_array",
]


def vector_fitting(w, H, order: int, Ts: float = 0.0, feedthrough: bool = True,
                   weight: str = "uniform", max_iterations: int = 50) -> VectorFittingResult:
    """A rational model of the frequency response H at w [rad/s] by vector fitting (Gustavsen &
    Semlyen 1999, relaxed; as `quell fitfrf`): H an N x p x m complex array (or N values for a
    SISO response), `order` common poles, continuous (Ts = 0) or discrete (x = exp(j w Ts));
    weight 'uniform' (absolute error) or 'relative' (1/|H|). Unstable poles are reflected."""
    h = _np.asarray(H, dtype=complex)
    if h.ndim == 1:
        h = h.reshape(-1, 1, 1)
    if h.ndim != 3:
        raise InvalidArgument(f"vector_fitting: H must be N or N x p x m, got {h.ndim}-D")
    return _quell._vector_fitting(_np.asarray(w, dtype=float), list(h), order, Ts, feedthrough,
                                  weight, max_iterations)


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


def c2d(sys: StateSpace, Ts: float, method: str = "zoh", prewarp_frequency: float = 0.0, *,
        input_delay=0.0, output_delay=0.0) -> StateSpace:
    """Discretizes a continuous model with sample time Ts [s]: method 'zoh', 'foh' or 'tustin'
    (prewarp_frequency [rad/s], tustin only; 0: none). input_delay / output_delay [s] (zoh only;
    MATLAB's InputDelay / OutputDelay): a number for every input (output) or one per channel;
    the delayed model discretized exactly, a delay of d*Ts + theta becoming d + 1 samples of
    past inputs (outputs) as extra states, both sides at once too. Raises InvalidArgument for a
    discrete sys, Ts <= 0, an unknown method, a negative delay, a per-channel list of the wrong
    length or delays with another method than zoh; NumericalError when tustin's alpha I - A is
    singular."""
    delays = [_np.asarray(d, dtype=float) for d in (input_delay, output_delay)]
    if not any(d.any() for d in delays):
        return _quell.c2d(sys, Ts, method, prewarp_frequency)
    if method != "zoh":
        raise InvalidArgument(f"c2d: delays are discretized with method 'zoh', got '{method}'")
    common = [float(d) if d.ndim == 0 else 0.0 for d in delays]
    each = [[] if d.ndim == 0 else list(d.ravel()) for d in delays]
    return _quell._c2d_delayed(sys, Ts, common[0], common[1], each[0], each[1])


def gram(sys, type: str):
    """Controllability ('c': A Wc + Wc A^T + B B^T = 0) or observability ('o') Gramian, n x n
    (discrete: the Stein equations; O(n^2) for a modal A), as python-control's gram. A
    DescriptorSystem: the generalized equations (SLICOT SG03AD), DescriptorSystem.gram. Raises
    InvalidArgument for an unstable or marginal model (naming its least stable pole) or another
    type."""
    if isinstance(sys, DescriptorSystem):
        return sys.gram(type)
    return _quell.gram(sys, type)


def balred(sys: StateSpace, orders: int, method: str = "matchdc", *, input_weight=None,
           output_weight=None) -> StateSpace:
    """The reduced model of `orders` states, as python-control's balred(sys, orders, method) and
    MATLAB's: balanced truncation ('truncate') or singular perturbation with matched DC gain
    ('matchdc'). A model with unstable (or marginal) poles is split G = G_s + G_u (SLICOT TB01KD)
    and only G_s reduced (balred_unstable; orders counts every state); input_weight W /
    output_weight V: frequency-weighted balanced reduction of ||V (G - Gr) W|| (weighted_balred,
    SLICOT AB09ID). Raises InvalidArgument for an order outside the unstable states..n or
    another method; NumericalError when A22 of the balanced model is singular (matchdc)."""
    if input_weight is not None or output_weight is not None:
        return weighted_balred(sys, orders, input_weight, output_weight, method).sys
    if sys.isctime() and stability(sys) != "stable":
        return balred_unstable(sys, orders, method).sys
    return _quell.balred(sys, orders, method)


def _state_matrices(A, other, name: str, rows: bool):
    # (A, B) or (A, C) of python-control's ctrb / obsv / place as a StateSpace of those matrices.
    a = _np.atleast_2d(_np.asarray(A, dtype=float))
    x = _np.atleast_2d(_np.asarray(other, dtype=float))
    if rows:  # C: p x n
        return StateSpace(a, _np.zeros((a.shape[0], 1)), x, _np.zeros((x.shape[0], 1)))
    if x.shape[0] != a.shape[0] and x.shape[1] == a.shape[0]:
        raise InvalidArgument(f"{name}: B must have {a.shape[0]} rows, got {x.shape[0]}")
    return StateSpace(a, x, _np.zeros((1, a.shape[0])), _np.zeros((1, x.shape[1])))


def ctrb(A, B=None) -> RankedMatrix:
    """[B, AB, ..., A^(n-1) B] and its rank (python-control's ctrb(A, B), or ctrb(sys));
    numpy.asarray(result) is the matrix."""
    return _quell._ctrb(A if B is None else _state_matrices(A, B, "ctrb", rows=False))


def obsv(A, C=None) -> RankedMatrix:
    """[C; CA; ...; C A^(n-1)] and its rank (python-control's obsv(A, C), or obsv(sys));
    numpy.asarray(result) is the matrix."""
    return _quell._obsv(A if C is None else _state_matrices(A, C, "obsv", rows=True))


def place(A, B, p=None) -> PlaceResult:
    """Pole placement u = -K x with eig(A - B K) = p (SLICOT SB01BD, Varga's Schur method):
    python-control's place(A, B, p), or place(sys, p). numpy.asarray(result) is K. For several
    inputs K is Varga's, not the robust method's (python-control/MATLAB place), the poles agree.
    Raises InvalidArgument for a wrong count of poles or a set not closed under conjugation,
    NumericalError when (A, B) is not controllable."""
    if p is None:
        sys, poles = A, B
    else:
        sys, poles = _state_matrices(A, B, "place", rows=False), p
    return _quell._place(sys, _np.atleast_1d(_np.asarray(poles, dtype=complex)))


def _square(X) -> _np.ndarray:
    return _np.atleast_2d(_np.asarray(X, dtype=float))


def lyap(A, Q, C=None, E=None):
    """python-control's lyap: lyap(A, Q) solves A X + X A^T + Q = 0 (any Q; SLICOT SB03MD, a
    non-symmetric Q as the Sylvester equation), lyap(A, Q, C) the Sylvester equation
    A X + X Q + C = 0 (SB04MD), lyap(A, Q, None, E) the generalized A X E^T + E X A^T + Q = 0
    (SG03AD). Returns a LyapunovSolution / SylvesterSolution (X, residual; numpy.asarray gives
    X). Raises InvalidArgument on sizes, NumericalError for a singular equation."""
    a, q = _square(A), _square(Q)
    if C is not None and E is not None:
        raise InvalidArgument("lyap: give C (Sylvester) or E (generalized), not both")
    if C is not None:
        return _quell._sylvester(a, q, _square(C))
    if E is not None:
        return _quell._glyap(a, _square(E), q)
    return _quell._lyap(a, q)


def dlyap(A, Q, C=None, E=None):
    """python-control's dlyap: dlyap(A, Q) solves A X A^T - X + Q = 0 (SB03MD), dlyap(A, Q, C)
    the Sylvester equation A X Q^T - X + C = 0 (python-control's convention; MATLAB's
    dlyap(A, B, C) is A X B - X + C = 0, i.e. Q = B^T here; SB04QD), dlyap(A, Q, None, E) the
    generalized A X A^T - E X E^T + Q = 0 (SG03AD). Returns as lyap."""
    a, q = _square(A), _square(Q)
    if C is not None and E is not None:
        raise InvalidArgument("dlyap: give C (Sylvester) or E (generalized), not both")
    if C is not None:
        return _quell._dsylvester(a, _np.ascontiguousarray(q.T), _square(C))
    if E is not None:
        return _quell._dglyap(a, _square(E), q)
    return _quell._dlyap(a, q)


def dss(A, B, C, D, E, dt: float = 0.0) -> DescriptorSystem:
    """A descriptor model E x' = A x + B u, y = C x + D u in MATLAB's argument order
    dss(A, B, C, D, E) (D a scalar 0: zero). Raises InvalidArgument naming a wrong size."""
    a = _matrix(A, None, None, "A")
    b = _matrix(B, None, None, "B")
    c = _matrix(C, None, None, "C")
    return DescriptorSystem(_matrix(E, None, None, "E"), a, b, c,
                            _matrix(D, c.shape[0], b.shape[1], "D"), float(dt))


def initial_response(sys: StateSpace, T=None, X0=0.0) -> TimeResponse:
    """python-control's initial_response(sys, T, X0): the free response from X0 (n entries, or
    a scalar for every state) on T (None: a grid from the poles). Also quell.initial(sys, X0,
    T)."""
    x0 = _np.broadcast_to(_np.asarray(X0, dtype=float), (sys.nstates,)).copy()
    return initial(sys, x0, None if T is None else _np.asarray(T, dtype=float))
