"""Robust analysis, identification and poses from Python (issues 19, 20, 22) against closed forms
and against the CLI of the same build on the same data."""

import json

import numpy as np
import pytest
import scipy.sparse as sp

import quell

# The lower bound's power iteration and AB13MD's upper bound meet on these small problems to
# AB13MD's accuracy; the closed forms below are exact.
kMu = 1e-6
# Identification from noise-free records of a system of the identified order: exact to rounding
# (tests/identification use 1e-8 relative as well).
kIdentified = 1e-8
# Frequencies of two paths through the same library (at_pose + modal analysis in Python, `quell
# modal --pose` in the CLI): the same arithmetic, printed with 17 digits.
kSamePath = 1e-12


def test_mussv_of_a_full_block_is_the_largest_singular_value():
    rng = np.random.default_rng(3)
    M = rng.standard_normal((3, 3)) + 1j * rng.standard_normal((3, 3))
    r = quell.mussv(M, "3,3")
    sigma = np.linalg.svd(M, compute_uv=False)[0]
    assert r.upper == pytest.approx(sigma, rel=kMu)
    assert r.lower == pytest.approx(sigma, rel=kMu)
    # Its worst perturbation makes I - M Delta singular, at norm 1/mu.
    assert abs(np.linalg.det(np.eye(3) - M @ r.Delta)) < 1e-9
    assert np.linalg.svd(r.Delta, compute_uv=False)[0] == pytest.approx(1 / r.lower, rel=1e-9)


def test_mussv_of_a_diagonal_matrix_with_scalar_blocks_is_its_largest_entry(cli):
    M = np.diag([2.0, 3.0j])
    r = quell.mussv(M, "1,1;1,1")
    assert r.upper == pytest.approx(3.0, rel=kMu)
    assert r.lower == pytest.approx(3.0, rel=kMu)
    (cli.cwd / "M.json").write_text(json.dumps({"re": [[2, 0], [0, 0]], "im": [[0, 0], [0, 3]]}))
    theirs = cli.json("mussv", "M.json", "--blocks", "1,1;1,1")
    assert theirs["upper"] == pytest.approx(r.upper, rel=1e-14)
    assert theirs["lower"] == pytest.approx(r.lower, rel=1e-14)


def test_robstab_of_a_real_scalar_loop_is_one_over_its_dc_gain():
    # M(s) = 2/(s + 1) with a real delta: mu(M(jw)) = |M(jw)| where M(jw) is real, i.e. at w = 0.
    M = quell.ss([[-1.0]], [[1.0]], [[2.0]], 0)
    r = quell.robstab(M, "-1,0")
    assert r.lower == pytest.approx(0.5, rel=kMu)
    assert r.upper == pytest.approx(0.5, rel=kMu)
    assert r.critical_frequency == pytest.approx(0.0, abs=1e-9)
    assert r.certified is None
    # Certified over every frequency too: M(jw) is real at w = 0 only, the same margin from below.
    r = quell.robstab(M, "-1,0", certify=True)
    assert r.certified is not None
    assert r.certified.frequency_covered == float("inf")
    assert 0.98 * 0.5 <= r.certified.lower <= 0.5


def two_resonators():
    # tests/cli/test_cli_wcgain.cpp: two unit masses on springs 100 and k2 in [60, 160], c = 0.1,
    # one force on both, e = y = v1 + v2; under u = -0.2 y the worst case is k2 = 100, gain 4 at
    # 10 rad/s (2/(c + 2 g)).
    M = sp.identity(2, format="csc")
    C = sp.csc_matrix(np.diag([0.1, 0.1]))
    K = sp.csc_matrix(np.diag([100.0, 80.0]))
    F = np.ones((2, 2))
    Cd = np.zeros((2, 2))
    Cv = np.ones((2, 2))
    k2 = quell.spring(quell.ureal("k2", 80, 60, 160), 1, -1, 2)
    return quell.uncertain_second_order(M, C, K, F, Cd, [k2], Cv=Cv)


def test_wcgain_of_two_resonators_is_their_coincidence(cli):
    plant = two_resonators()
    assert plant.blocks == "-1,0"
    K = quell.gain(np.array([[0.2]]))
    r = quell.wcgain(plant, K)
    assert r.lower == pytest.approx(4.0, rel=1e-8)
    assert r.worst[0] == pytest.approx(100.0, rel=1e-4)
    assert r.lower <= r.upper <= 1.05 * r.lower
    # The same through the CLI on the same data.
    (cli.cwd / "plant.json").write_text(json.dumps({
        "M": [[1, 0], [0, 1]], "C": [[0.1, 0], [0, 0.1]], "K": [[100, 0], [0, 80]],
        "F": [[1, 1], [1, 1]], "Cd": [[0, 0], [0, 0]], "Cv": [[1, 1], [1, 1]]}))
    quell.save_model(K, cli.cwd / "K.mat")
    theirs = cli.json("wcgain", "plant.json", "--controller", "K.mat", "--param",
                      "spring,k2,80,60,160,1,-1")
    assert theirs["lower"] == pytest.approx(r.lower, rel=1e-12)
    assert theirs["upper"] == pytest.approx(r.upper, rel=1e-12)


def test_an_instantiated_plant_has_the_poles_of_its_parameter_values():
    plant = two_resonators()
    sys = quell.instantiate(plant, [120.0])
    # Open loop: each mass on its own spring, s^2 + 0.1 s + k = 0.
    expected = np.concatenate([np.roots([1, 0.1, 100.0]), np.roots([1, 0.1, 120.0])])
    assert np.sort_complex(sys.poles()) == pytest.approx(np.sort_complex(expected), rel=1e-12)
    samples = quell.usample(plant, 50, seed=7)
    assert len(samples) == 50 and all(60 <= s[0] <= 160 for s in samples)
    assert quell.usample(plant, 50, seed=7) == samples


def test_a_loop_delay_margin_stays_below_the_closed_form_and_matches_the_cli(cli):
    # 1/(s(s + 1)) under u = -y: w_c^2 = (sqrt(5) - 1)/2, tau_max = (pi/2 - atan w_c)/w_c.
    wc = np.sqrt(0.5 * (np.sqrt(5.0) - 1.0))
    tau_max = (0.5 * np.pi - np.arctan(wc)) / wc
    tau = 0.5 * tau_max
    M, C, K = (sp.csc_matrix(np.array([[v]])) for v in (1.0, 1.0, 0.0))
    lag = quell.uncertain_second_order(M, C, K, np.ones((1, 1)), np.ones((1, 1)), [])
    plant = quell.add_loop_delay(lag, "delay", tau, [0])
    assert plant.blocks == "1,1" and plant.value_names == ["delay"]
    controller = quell.gain(np.array([[1.0]]))
    r = quell.robstab_plant(plant, controller)
    assert 1.0 <= r.margin.lower and r.margin.lower * tau <= tau_max
    assert len(r.delay_Delta) == 1 and r.destabilizing[0] > 0.0
    (cli.cwd / "lag.json").write_text(json.dumps(
        {"M": [[1]], "C": [[1]], "K": [[0]], "F": [[1]], "Cd": [[1]]}))
    quell.save_model(controller, cli.cwd / "K.mat")
    theirs = cli.json("robstab", "lag.json", "--controller", "K.mat", "--delay", repr(float(tau)))
    assert theirs["lower"] == pytest.approx(r.margin.lower, rel=1e-12)
    assert theirs["destabilizing"]["delay"] == pytest.approx(r.destabilizing[0], rel=1e-12)


def mode_system(Ts):
    """A discrete model of two modes (2 and 5 Hz, damping 0.02 and 0.05), one input, two
    outputs: the poles exp(s Ts) are known in closed form."""
    modes = [(2 * np.pi * 2, 0.02), (2 * np.pi * 5, 0.05)]
    A = np.zeros((4, 4))
    for k, (w, z) in enumerate(modes):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0, 1], [-w * w, -2 * z * w]]
    continuous = quell.ss(A, [[0], [1], [0], [1]], [[1, 0, 1, 0], [0, 1, 0, -1]], 0)
    return quell.c2d(continuous, Ts), modes


def discrete_poles(modes, Ts):
    poles = []
    for w, z in modes:
        s = -z * w + 1j * w * np.sqrt(1 - z * z)
        poles += [np.exp(s * Ts), np.exp(np.conj(s) * Ts)]
    return np.sort_complex(np.array(poles))


@pytest.mark.parametrize("method", ["n4sid", "moesp"])
def test_n4sid_recovers_the_poles_of_noise_free_records(method):
    Ts = 0.01
    sys, modes = mode_system(Ts)
    rng = np.random.default_rng(11)
    u = rng.standard_normal((2000, 1))
    y = quell.lsim(sys, u, np.arange(2000) * Ts).y
    r = quell.n4sid(u, y, Ts, order=4, method=method)
    assert r.order == 4
    assert r.model.dt == pytest.approx(Ts)
    assert np.sort_complex(r.model.poles()) == pytest.approx(discrete_poles(modes, Ts),
                                                             rel=kIdentified)
    identified = quell.modal_parameters(r.model)
    assert [m.frequency for m in identified] == pytest.approx([w for w, _ in modes], rel=1e-7)
    assert [m.damping for m in identified] == pytest.approx([z for _, z in modes], rel=1e-6)


def test_era_realizes_the_impulse_response():
    Ts = 0.01
    sys, modes = mode_system(Ts)
    # Markov parameters h0 = D, hk = C A^(k-1) B.
    markov = [sys.D] + [sys.C @ np.linalg.matrix_power(sys.A, k - 1) @ sys.B for k in range(1, 60)]
    r = quell.era(markov, Ts, order=4)
    assert np.sort_complex(r.model.poles()) == pytest.approx(discrete_poles(modes, Ts),
                                                             rel=kIdentified)


def test_eras_stabilization_diagram_selects_the_modes_of_the_impulse_response():
    Ts = 0.01
    sys, modes = mode_system(Ts)
    markov = [sys.D] + [sys.C @ np.linalg.matrix_power(sys.A, k - 1) @ sys.B for k in range(1, 60)]
    d = quell.era_stabilization_diagram(markov, Ts, 2, 10)
    assert [o.order for o in d.orders] == list(range(2, 11))
    assert d.block_rows == 29
    # Noise-free parameters: ERA is exact to rounding from the true order (4) on.
    assert [s.mode.frequency for s in d.selected] == pytest.approx([w for w, _ in modes],
                                                                   rel=1e-8)
    assert [s.mode.damping for s in d.selected] == pytest.approx([z for _, z in modes], rel=1e-8)


def test_the_stabilization_diagram_selects_the_true_modes():
    Ts = 0.01
    sys, modes = mode_system(Ts)
    rng = np.random.default_rng(5)
    u = rng.standard_normal((3000, 1))
    y = quell.lsim(sys, u, np.arange(3000) * Ts).y
    # 0.1 % output noise: the orders above the true one then fit noise modes, not rounding.
    y += 1e-3 * np.std(y, axis=0) * rng.standard_normal(y.shape)
    d = quell.stabilization_diagram(u, y, Ts, 2, 8)
    assert [o.order for o in d.orders] == list(range(2, 9))
    # Within the stability criterion's 1 % frequency tolerance of the true modes.
    assert [s.mode.frequency for s in d.selected] == pytest.approx([w for w, _ in modes],
                                                                   rel=1e-2)


def test_a_structure_at_a_pose_has_the_clis_frequencies(cli, example):
    path = example("two_link/structure.yaml")
    s = quell.fem.read_structure(path)
    assert s.joint_variables == ["q2"]
    pose = quell.fem.parse_pose(s, "q2=30deg")
    assert pose.values["q2"] == pytest.approx(np.pi / 6, rel=1e-15)
    ours = quell.modal.analysis(quell.fem.at_pose(s, "q2=30deg"), modes=8).omega / (2 * np.pi)
    theirs = cli.json("modal", path, "--modes", "8", "--pose", "q2=30deg")["frequencies_hz"]
    assert ours == pytest.approx(theirs, rel=kSamePath, abs=1e-9)


def test_tracked_modes_at_each_pose_are_that_poses_modes(example):
    s = quell.fem.read_structure(example("two_link/structure.yaml"))
    poses = quell.fem.parse_pose_sweep(s, "q2=0:30:90deg")
    tracking = quell.modal.track_modes(s, poses, modes=6)
    assert len(tracking.poses) == 4
    for tracked in tracking.poses:
        alone = quell.modal.analysis(quell.fem.at_pose(s, tracked.pose), modes=10).omega
        alone_hz = alone / (2 * np.pi)
        assert tracked.frequencies_hz == pytest.approx(alone_hz[tracked.order], rel=1e-10,
                                                       abs=1e-9)


def test_bad_input_names_what_is_wrong(example):
    with pytest.raises(quell.InvalidArgument, match="'1,1;1,1'|block"):
        quell.mussv(np.eye(3), "1,1;1,1")
    with pytest.raises(quell.InvalidArgument, match="inverted"):
        quell.ureal("k", 80, 160, 60)
    with pytest.raises(quell.InvalidArgument, match="method"):
        quell.n4sid(np.zeros((10, 1)), np.zeros((10, 1)), 0.1, method="ssest")
    s = quell.fem.read_structure(example("two_link/structure.yaml"))
    with pytest.raises(quell.InvalidArgument, match="q3"):
        quell.fem.parse_pose(s, "q3=1")


def test_update_of_the_two_link_example_gives_the_clis_fit(cli, example):
    """quell.fem.update against `quell update` on examples/two_link (README: Model updating): the
    same fitted parameters and frequencies, and thesis Table 3.3 met to 0.1 %."""
    structure = example("two_link/structure_update.yaml")
    targets = example("two_link/update_targets.yaml")
    parameters = [("materials.steel.E", 1.5e11, 2.5e11), ("masses[0].mass", 0.0, 0.1),
                  ("masses[1].mass", 0.0, 0.1)]
    fit = quell.fem.update(quell.fem.read_structure(structure), targets, parameters)
    theirs = cli.json("update", structure, "--targets", targets, "--parameters",
                      ",".join(f"{p}[{lo:g}:{hi:g}]" for p, lo, hi in parameters), "-o",
                      "updated.yaml")
    assert [p.path for p in fit.parameters] == [p["path"] for p in theirs["parameters"]]
    for ours, other in zip(fit.parameters, theirs["parameters"]):
        assert ours.fitted == pytest.approx(other["fitted"], rel=1e-12, abs=1e-15)
    assert fit.converged
    assert max(abs(t.error) for t in fit.targets) < 1e-3
    assert len(fit.singular_values) == 3
    with pytest.raises(quell.InvalidArgument, match="stel"):
        quell.fem.update(quell.fem.read_structure(structure), targets,
                         [("materials.stel.E", 1e11, 3e11)])


def test_monte_carlo_of_two_resonators_stays_under_the_worst_case():
    """Every k2 in [60, 160] gives a stable loop under u = -0.2 y (each mode damped by the
    feedback), and no sample's gain exceeds wcgain's worst case, 4 at k2 = 100."""
    plant = two_resonators()
    K = quell.gain(np.array([[0.2]]))
    r = quell.monte_carlo(plant, K, samples=300, seed=3)
    assert r.stable_count == 300 and r.stable_fraction == 1.0
    assert len(r.values) == 300 and all(60 <= v[0] <= 160 for v in r.values)
    assert r.hinf_distribution.max <= 4.0 * (1 + 1e-8)
    assert r.hinf_distribution.min <= r.hinf_distribution.median <= r.hinf_distribution.max
    # A second method: the norm of one sample's loop (u = -K y: Fl(P, -K)), rebuilt from its
    # parameter value.
    k = 17
    loop = quell.lft(quell.instantiate(plant, r.values[k]), quell.gain(np.array([[-0.2]])))
    assert quell.norm(loop, "inf") == pytest.approx(r.hinf[k], rel=1e-8)


def test_musyn_with_one_full_block_is_the_hinf_design(cli, two_link_plant):
    """With one full complex block the D scale is a scalar that cancels: D-K is hinfsyn (the
    2L2JM mixed-sensitivity plant of test_against_cli.py: 1 measurement, 2 controls)."""
    P = quell.load_model(two_link_plant / "P.mat")
    nz, nw = P.noutputs - 1, P.ninputs - 2
    r = quell.musyn(P, f"{nw},{nz}", 1, 2)
    assert r.stop == "no_scales" and len(r.history) == 1
    assert r.gamma == pytest.approx(quell.hinfsyn(P, 1, 2).gamma, rel=1e-12)
    assert r.peak_mu <= r.history[0].peak_mu


def test_n4sid_of_two_experiments_equals_the_whole_record():
    """Two halves of one record as two experiments: the same poles as the whole (IB01AD's
    sequential batches; noise-free, the system's own order)."""
    Ts = 0.01
    sys, modes = mode_system(Ts)
    rng = np.random.default_rng(13)
    u = rng.standard_normal((4000, 1))
    y = quell.lsim(sys, u, np.arange(4000) * Ts).y
    both = quell.n4sid([u[:2000], u[2000:]], [y[:2000], y[2000:]], Ts, order=4)
    assert np.sort_complex(both.model.poles()) == pytest.approx(discrete_poles(modes, Ts),
                                                                rel=kIdentified)


def test_vector_fitting_recovers_the_poles_of_a_sampled_response():
    """The FRF of two known modes sampled at 400 frequencies, fitted with 4 poles: the poles
    s = -zeta w +- j w sqrt(1 - zeta^2) to 1e-8 (noise-free)."""
    modes = [(2 * np.pi * 2, 0.02), (2 * np.pi * 5, 0.001)]
    A = np.zeros((4, 4))
    for k, (w, z) in enumerate(modes):
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0, 1], [-w * w, -2 * z * w]]
    sys = quell.ss(A, [[0], [1], [0], [1]], [[1, 0, 1, 0]], 0)
    w = np.linspace(1, 60, 400)
    r = quell.vector_fitting(w, quell.freqresp(sys, w), order=4)
    expected = np.sort_complex(np.array([p for w0, z in modes for p in (
        complex(-z * w0, w0 * np.sqrt(1 - z * z)), complex(-z * w0, -w0 * np.sqrt(1 - z * z)))]))
    assert r.converged
    assert np.sort_complex(np.asarray(r.poles)) == pytest.approx(expected, rel=kIdentified)
    assert r.relative_error < 1e-10
    with pytest.raises(quell.InvalidArgument, match="weight"):
        quell.vector_fitting(w, quell.freqresp(sys, w), order=4, weight="log")


def test_an_actuator_gain_margin_is_the_series_stiffness_over_the_feedback_gain():
    # tests/robust/test_robstab.cpp: the chain ground-100-m-200-m-150-m, the force and the
    # position at m2, u = 20 x2 (positive feedback): stable while 20 a < 1/(1/100 + 1/200 + 1/150),
    # so the gain range [0.8, 1.2] grows about 1 by (a* - 1)/0.2.
    Kc = np.array([[300.0, -200, 0], [-200, 350, -150], [0, -150, 150]])
    M = sp.identity(3, format="csc")
    C = sp.csc_matrix(0.05 * np.eye(3) + 2e-3 * Kc)
    F = np.array([[0.0], [0.0], [1.0]])
    Cd = np.array([[0.0, 0.0, 1.0]])
    a = quell.actuator_gain(quell.ureal("a", 1.0, 0.8, 1.2), 0)
    plant = quell.uncertain_second_order(M, C, sp.csc_matrix(Kc), F, Cd, [a])
    assert plant.blocks == "-1,0"
    critical = 1.0 / (1.0 / 100 + 1.0 / 200 + 1.0 / 150) / 20.0
    r = quell.robstab_plant(plant, quell.gain(np.array([[-20.0]])))
    assert r.margin.upper == pytest.approx((critical - 1.0) / 0.2, rel=1e-6)
    assert r.destabilizing[0] == pytest.approx(critical, rel=1e-6)
