"""The control toolbox of issue 18 from Python: margins, zeros, dcgain, damp, ctrb/obsv, place,
minreal, d2c/d2d, delayed c2d, thiran, initial_response, h2syn, hinfsyn (discrete, fixed gamma),
DescriptorSystem, lyap/dlyap (Sylvester, generalized), balred of unstable and weighted models.

Oracles: python-control (an independent implementation: polynomial crossovers, numpy/scipy
eigenvalues, slycot) where it has the function, to rounding; the quell CLI's --json on the same
files (the same library: to the 17 printed digits); closed forms where they exist.
"""

import json

import numpy as np
import pytest

import quell

control = pytest.importorskip("control")

# The CLI prints doubles with 17 significant digits: they parse back exactly.
kSameRelative = 1e-14
# python-control finds the crossovers as roots of polynomials (numpy.roots) and its eigenvalues
# with LAPACK in another order of operations: agreement to ~1e-12 on these small loops.
kIndependentRelative = 1e-9

A3 = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-10.0, -10.0, -10.0]]


def matlab_allmargin_loop():
    """L = 25/(s^3 + 10 s^2 + 10 s + 10), MATLAB's allmargin example (controllable form)."""
    return quell.ss(A3, [[0.0], [0.0], [1.0]], [[25.0, 0.0, 0.0]], 0.0)


def same_roots(ours, theirs, rel):
    """Equal multisets of complex numbers: each of `theirs` within rel of one of `ours`, the same
    count (matched by distance: a sort can swap a conjugate pair whose real parts differ in the
    last bit)."""
    ours, theirs = np.asarray(ours, dtype=complex), np.asarray(theirs, dtype=complex)
    assert ours.shape == theirs.shape
    for z in theirs:
        assert np.min(np.abs(ours - z)) <= rel * max(abs(z), 1e-300), (z, ours)
    return True


def test_margin_equals_python_control():
    L = matlab_allmargin_loop()
    gm, pm, wcg, wcp = quell.margin(L)
    theirs = control.margin(L.to_control())
    assert (gm, pm, wcg, wcp) == pytest.approx(theirs, rel=kIndependentRelative)
    # Closed form: the phase crossover of 25/(s^3 + 10 s^2 + 10 s + 10) is at sqrt(10), where
    # L = 25/(10 - 100) and GM = 90/25 = 3.6 (MATLAB's page prints 3.6 at 3.1623).
    assert gm == pytest.approx(3.6, rel=1e-12)
    assert wcg == pytest.approx(np.sqrt(10.0), rel=1e-12)


def test_allmargin_equals_python_control_and_the_cli(cli):
    L = matlab_allmargin_loop()
    ours = quell.allmargin(L)
    gm, pm, _, wpc, wgc, _ = control.stability_margins(L.to_control(), returnall=True)
    assert ours.gain_margin == pytest.approx(np.atleast_1d(gm), rel=kIndependentRelative)
    assert ours.gm_frequency == pytest.approx(np.atleast_1d(wpc), rel=kIndependentRelative)
    assert ours.phase_margin_deg == pytest.approx(np.atleast_1d(pm), rel=kIndependentRelative)
    assert ours.pm_frequency == pytest.approx(np.atleast_1d(wgc), rel=kIndependentRelative)
    quell.save_model(L, cli.cwd / "L.json")
    theirs = cli.json("allmargin", "L.json")
    assert ours.gain_margin == pytest.approx(theirs["GainMargin"], rel=kSameRelative)
    assert ours.delay_margin == pytest.approx(theirs["DelayMargin"], rel=kSameRelative)
    assert ours.stable == theirs["Stable"]


def test_diskmargin_equals_the_cli(cli):
    L = matlab_allmargin_loop()
    quell.save_model(L, cli.cwd / "L.json")
    ours = quell.diskmargin(L, skew=0.5)
    theirs = cli.json("diskmargin", "L.json", "--skew", "0.5")
    assert ours.alpha == pytest.approx(theirs["DiskMargin"], rel=kSameRelative)
    assert ours.gain_margin == pytest.approx(tuple(theirs["GainMargin"]), rel=kSameRelative)
    assert ours.frequency == pytest.approx(theirs["Frequency"], rel=kSameRelative)
    two = quell.append(L, L)
    channels, multiloop = quell.diskmargin(two)
    assert len(channels) == 2 and multiloop.lower_bound
    assert channels[0].alpha == pytest.approx(quell.diskmargin(L).alpha, rel=1e-9)


def test_zeros_of_a_system_built_from_known_zeros():
    # G(s) = (s + 1)(s + 3)/((s + 2)(s + 4)(s + 5)): numerator s^2 + 4 s + 3.
    den = np.poly([-2.0, -4.0, -5.0])
    A = np.vstack([np.eye(2, 3, 1), -den[:0:-1]])
    sys = quell.ss(A, [[0.0], [0.0], [1.0]], [[3.0, 4.0, 1.0]], 0.0)
    assert same_roots(quell.zeros(sys), [-3.0, -1.0], rel=1e-12)
    assert same_roots(quell.zero(sys), control.zeros(sys.to_control()), rel=kIndependentRelative)


def test_dcgain_and_damp_equal_python_control(example):
    sys = quell.load_model(example("cantilever/cantilever.json"))
    assert np.asarray(quell.dcgain(sys)) == pytest.approx(
        np.atleast_2d(control.dcgain(sys.to_control())), rel=1e-10)
    wn, zeta, poles = quell.damp(sys)
    twn, tzeta, tpoles = control.damp(sys.to_control(), doprint=False)
    order = np.lexsort((np.imag(tpoles), twn))
    assert wn == pytest.approx(twn[order], rel=1e-10)
    assert zeta == pytest.approx(tzeta[order], rel=1e-8)
    assert same_roots(poles, tpoles, rel=1e-10)


def test_ctrb_obsv_equal_python_control():
    A, B, C = np.array(A3), np.array([[0.0], [1.0], [2.0]]), np.array([[1.0, 0.0, -1.0]])
    Wc = quell.ctrb(A, B)
    assert np.asarray(Wc) == pytest.approx(control.ctrb(A, B), rel=1e-14)
    assert Wc.rank == np.linalg.matrix_rank(control.ctrb(A, B))
    assert np.asarray(quell.obsv(A, C)) == pytest.approx(control.obsv(A, C), rel=1e-14)
    assert quell.obsv(quell.ss(A, B, C, 0)).rank == np.linalg.matrix_rank(control.obsv(A, C))


def test_place_equals_python_control():
    A, B = np.array(A3), np.array([[0.0], [0.0], [1.0]])
    p = [-1.0, -2.0 + 1.0j, -2.0 - 1.0j]
    r = quell.place(A, B, p)
    # SISO: the gain is unique, so SB01BD's and python-control's (scipy's) K agree.
    assert np.asarray(r) == pytest.approx(control.place(A, B, p), rel=kIndependentRelative)
    assert same_roots(r.poles, p, rel=1e-10)
    assert np.asarray(quell.place(quell.ss(A, B, np.eye(3), 0), p).K) == pytest.approx(r.K)


def test_lyap_and_dlyap_equal_python_control():
    rng = np.random.default_rng(18)
    A = rng.standard_normal((4, 4)) - 4.0 * np.eye(4)
    Q = rng.standard_normal((4, 4))
    Q = Q @ Q.T
    B = rng.standard_normal((3, 3)) - 4.0 * np.eye(3)
    C = rng.standard_normal((4, 3))
    E = 2.0 * np.eye(4) + 0.3 * rng.standard_normal((4, 4))
    Ad = 0.2 * A
    same = dict(rel=1e-10, abs=1e-12)
    assert np.asarray(quell.lyap(A, Q)) == pytest.approx(control.lyap(A, Q), **same)
    assert np.asarray(quell.lyap(A, B, C)) == pytest.approx(control.lyap(A, B, C), **same)
    assert np.asarray(quell.lyap(A, Q, None, E)) == pytest.approx(
        control.lyap(A, Q, None, E), **same)
    assert np.asarray(quell.dlyap(Ad, Q)) == pytest.approx(control.dlyap(Ad, Q), **same)
    assert np.asarray(quell.dlyap(Ad, 0.2 * B, C)) == pytest.approx(
        control.dlyap(Ad, 0.2 * B, C), **same)
    assert np.asarray(quell.dlyap(Ad, Q, None, E)) == pytest.approx(
        control.dlyap(Ad, Q, None, E), **same)
    assert quell.lyap(A, Q).residual < 1e-13
    with pytest.raises(quell.InvalidArgument, match="lyap: C must be 4x3, got 3x3"):
        quell.lyap(A, B, np.eye(3))


def test_d2c_inverts_c2d_and_equals_the_cli(cli, example):
    sys = quell.load_model(example("cantilever/cantilever.json"))
    # The fastest mode, 3.3e4 rad/s, is below the Nyquist frequency pi/Ts for Ts <= 9e-5.
    back = quell.d2c(quell.c2d(sys, 5e-5))
    assert np.asarray(back.A) == pytest.approx(np.asarray(sys.A), abs=1e-9 * np.abs(sys.A).max())
    quell.save_model(quell.c2d(sys, 5e-5), cli.cwd / "Gd.json")
    status, _, err = cli("d2c", "Gd.json", "-o", "Gc.json")
    assert status == 0, err
    theirs = quell.load_model(cli.cwd / "Gc.json")
    assert np.array_equal(back.A, theirs.A) and np.array_equal(back.B, theirs.B)
    resampled = quell.d2d(quell.c2d(sys, 5e-5), 8e-5)
    assert np.asarray(resampled.A) == pytest.approx(np.asarray(quell.c2d(sys, 8e-5).A), abs=1e-9)
    with pytest.raises(quell.InvalidArgument):
        quell.d2c(sys)  # already continuous


def test_c2d_delays_and_thiran_equal_the_cli(cli):
    G = quell.ss([[-1.0, 2.0], [-2.0, -1.0]], [[1.0, 0.0], [0.5, 1.0]], [[1.0, 0.0], [0.3, 1.0]],
                 0.1 * np.ones((2, 2)))
    quell.save_model(G, cli.cwd / "G.json")
    ours = quell.c2d(G, 0.1, input_delay=[0.03, 0.25], output_delay=0.12)
    status, _, err = cli("c2d", "G.json", "--ts", "0.1", "--input-delay", "0.03,0.25",
                         "--output-delay", "0.12", "-o", "Gd.json")
    assert status == 0, err
    theirs = quell.load_model(cli.cwd / "Gd.json")
    for x, y in zip((ours.A, ours.B, ours.C, ours.D), (theirs.A, theirs.B, theirs.C, theirs.D)):
        assert np.array_equal(x, y)
    status, _, err = cli("thiran", "0.025", "--ts", "0.01", "-o", "T.json")
    assert status == 0, err
    assert np.array_equal(quell.thiran(0.025, 0.01).A, quell.load_model(cli.cwd / "T.json").A)
    with pytest.raises(quell.InvalidArgument, match="one entry per input"):
        quell.c2d(G, 0.1, input_delay=[0.1, 0.2, 0.3])
    with pytest.raises(quell.InvalidArgument, match="zoh"):
        quell.c2d(G, 0.1, "tustin", input_delay=0.1)


def test_minreal_equals_the_cli(cli):
    # A non-minimal realization: the third state is unobservable.
    sys = quell.ss([[-1.0, 0.0, 0.0], [0.0, -2.0, 0.0], [0.0, 0.0, -3.0]], [[1.0], [1.0], [1.0]],
                   [[1.0, 1.0, 0.0]], 0.0)
    quell.save_model(sys, cli.cwd / "G.json")
    theirs = cli.json("minreal", "G.json", "-o", "M.json")
    assert quell.minreal(sys).nstates == theirs["minimal_states"] == 2
    assert control.minreal(sys.to_control(), verbose=False).nstates == 2


def test_initial_response_of_a_first_order_lag():
    # Oracle: x' = -2 x from x0 = 3: y = 3 exp(-2 t).
    sys = quell.ss([[-2.0]], [[1.0]], [[1.0]], 0.0)
    T = np.linspace(0.0, 1.0, 11)
    t, y = quell.initial_response(sys, T, 3.0)
    assert y[:, 0] == pytest.approx(3.0 * np.exp(-2.0 * T), rel=1e-12)


def first_order_plant(dt=0.0):
    """P: x' = x + w + u, z = [x; u], y = x + v (inputs [w, v, u], outputs [z1, z2, y]), the
    first-order problem of tests/control/first_order_problem.hpp with a = 1."""
    A, B = [[1.0]], [[1.0, 0.0, 1.0]]
    C = [[1.0], [0.0], [1.0]]
    D = [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]
    sys = quell.ss(A, B, C, D)
    return quell.c2d(sys, dt) if dt else sys


def test_h2syn_equals_python_control_and_the_cli(cli):
    P = first_order_plant()
    ours = quell.h2syn(P, 1, 1)
    K = control.h2syn(P.to_control(), 1, 1)
    closed = P.to_control().lft(K)
    assert ours.closed_loop_h2 == pytest.approx(control.norm(closed, 2), rel=1e-9)
    quell.save_model(P, cli.cwd / "P.json")
    theirs = cli.json("h2syn", "P.json", "--nmeas", "1", "--ncon", "1")
    assert ours.closed_loop_h2 == pytest.approx(theirs["closed_loop_h2"], rel=kSameRelative)


def test_hinfsyn_discrete_and_fixed_gamma_equal_the_cli(cli):
    Pd = first_order_plant(0.1)
    quell.save_model(Pd, cli.cwd / "Pd.json")
    ours = quell.hinfsyn(Pd, 1, 1)
    theirs = cli.json("hinfsyn", "Pd.json", "--nmeas", "1", "--ncon", "1")
    assert ours.gamma == pytest.approx(theirs["gamma"], rel=kSameRelative)
    P = first_order_plant()
    # Oracle (by hand, tests/control/first_order_problem.hpp): gamma_opt = a + sqrt(a^2 + 2).
    optimum = 1.0 + np.sqrt(3.0)
    assert optimum <= quell.hinfsyn(P, 1, 1).gamma <= optimum / (1.0 - 1e-3) * (1.0 + 1e-9)
    quell.save_model(P, cli.cwd / "P.json")
    fixed = quell.hinfsyn(P, 1, 1, gamma=3.0)
    theirs = cli.json("hinfsyn", "P.json", "--nmeas", "1", "--ncon", "1", "--gamma", "3")
    assert fixed.gamma == pytest.approx(theirs["gamma"], rel=kSameRelative)
    assert fixed.closed_loop_hinf <= 3.0 * (1.0 + 1e-9)


def test_descriptor_system_equals_its_explicit_form_and_the_cli(cli):
    rng = np.random.default_rng(18)
    F = np.diag([-1.0, -3.0, -10.0]) + 0.1 * rng.standard_normal((3, 3))
    G, C, D = rng.standard_normal((3, 2)), rng.standard_normal((2, 3)), rng.standard_normal((2, 2))
    E = 2.0 * np.eye(3) + 0.3 * rng.standard_normal((3, 3))
    sys = quell.dss(E @ F, E @ G, C, D, E)
    explicit = quell.ss(F, G, C, D)
    tol = dict(rel=1e-10, abs=1e-12)
    assert np.asarray(sys.to_ss().A) == pytest.approx(F, **tol)
    assert same_roots(sys.poles(), explicit.poles(), rel=1e-10)
    assert same_roots(quell.zeros(sys), quell.zeros(explicit), rel=1e-10)
    for kind in ("c", "o"):
        W = quell.gram(explicit, kind)
        assert np.asarray(quell.gram(sys, kind)) == pytest.approx(W, **tol)
        R = sys.gram(kind + "f")
        assert R.T @ R == pytest.approx(W, **tol)
    (cli.cwd / "d.json").write_text(json.dumps(
        {"E": E.tolist(), "A": (E @ F).tolist(), "B": (E @ G).tolist(), "C": C.tolist(),
         "D": D.tolist()}))
    theirs = cli.json("dss", "d.json")
    assert np.asarray(sys.gram("c")) == pytest.approx(np.array(theirs["Wc"]), rel=kSameRelative)
    zeros = np.array(theirs["zeros"])
    assert same_roots(sys.zeros(), zeros[:, 0] + 1j * zeros[:, 1], rel=kSameRelative)


def test_balred_of_unstable_and_weighted_models_equals_the_cli(cli):
    A = np.array([[-1.0, 0.5, 0.0, 0.0], [0.0, -10.0, 0.0, 0.0], [0.0, 0.0, 2.0, 0.0],
                  [0.0, 0.0, 0.0, -30.0]])
    G = quell.ss(A, np.ones((4, 1)), np.ones((1, 4)), 0.0)
    quell.save_model(G, cli.cwd / "G.json")
    r = quell.balred_unstable(G, 2, "truncate")
    theirs = cli.json("balred", "G.json", "--order", "2", "--method", "truncate")
    assert r.sys.nstates == theirs["order"] == 2
    assert r.error_bound == pytest.approx(theirs["error_bound"], rel=kSameRelative)
    assert np.min(np.abs(r.sys.poles() - 2.0)) < 1e-12  # the unstable pole kept
    assert quell.balred(G, 2, "truncate").poles() == pytest.approx(r.sys.poles())
    W = quell.ss([[-5.0]], [[5.0]], [[1.0]], 0.0)
    quell.save_model(W, cli.cwd / "W.json")
    weighted = quell.weighted_balred(G, 2, input_weight=W)
    theirs = cli.json("balred", "G.json", "--order", "2", "--method", "truncate", "--wi",
                      "W.json")
    assert weighted.hsv == pytest.approx(theirs["hsv"], rel=kSameRelative)
    assert quell.balred(G, 2, "truncate", input_weight=W).nstates == 2
