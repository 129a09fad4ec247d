"""The bound functions against the CLI on the thesis systems (examples/): the same files in, the
same numbers out. Oracle: the quell binary of the same build, run on the same files. The two
call the same library, so equality is to rounding of the JSON text (17 digits): kSameRelative."""

import numpy as np
import pytest

import quell

# The CLI prints doubles with 17 significant digits: they parse back exactly, but sums over a
# list in the test (not in quell) can differ in the last bit.
kSameRelative = 1e-14


def test_modal_state_space_equals_quell_ss(cli, two_link_plant, example):
    table = quell.modal.read_table(example("two_link/twolink_modes.csv"))
    ours = quell.modal.state_space(table, ["tau1=hinge_rot", "d=L6_disp:disturbance",
                                           "tau2=middle_rot"], ["tip=tip_disp"], zeta=5e-5).sys
    theirs = quell.load_model(two_link_plant / "G.mat")
    for x, y in zip((ours.A, ours.B, ours.C, ours.D), (theirs.A, theirs.B, theirs.C, theirs.D)):
        assert np.array_equal(x, y)
    assert ours.input_groups == theirs.input_groups


def test_augw_equals_quell_augw(two_link_plant):
    G = quell.load_model(two_link_plant / "G.mat")
    P = quell.augw(G, quell.makeweight(1000, 10, 0.1), quell.weight_gain(0.01), None,
                   sensor_noise=1e-3)
    theirs = quell.load_model(two_link_plant / "P.mat")
    for x, y in zip((P.A, P.B, P.C, P.D), (theirs.A, theirs.B, theirs.C, theirs.D)):
        assert np.array_equal(x, y)


def test_hinfsyn_gives_the_clis_gamma(cli, two_link_plant):
    P = quell.load_model(two_link_plant / "P.mat")
    r = quell.hinfsyn(P, 1, 2)
    theirs = cli.json("hinfsyn", "P.mat", "--nmeas", "1", "--ncon", "2", "-o", "K.mat")
    assert r.gamma == pytest.approx(theirs["gamma"], rel=kSameRelative)
    assert r.closed_loop_hinf == pytest.approx(theirs["closed_loop_hinf"], rel=kSameRelative)
    assert r.shift_used == pytest.approx(theirs["shift_used"], rel=kSameRelative)
    K = quell.load_model(two_link_plant / "K.mat")
    assert np.array_equal(r.K.A, K.A) and np.array_equal(r.K.C, K.C)
    assert r.K.input_labels == K.input_labels and r.K.output_labels == K.output_labels


def test_norms_equal_quell_norm(cli, example):
    path = example("cantilever/cantilever.json")
    sys = quell.load_model(path)
    hinf = cli.json("norm", path, "--hinf")
    h2 = cli.json("norm", path, "--h2")
    assert quell.norm(sys, "inf") == pytest.approx(hinf["hinf"], rel=kSameRelative)
    assert quell.norm_hinf(sys).peak_frequency == pytest.approx(hinf["peak_rad_s"],
                                                                rel=kSameRelative)
    assert quell.norm(sys, 2) == pytest.approx(h2["h2"], rel=kSameRelative)


def test_poles_equal_quell_poles(cli, example):
    path = example("cantilever/cantilever.json")
    theirs = np.array(cli.json("poles", path)["poles"])
    ours = quell.load_model(path).poles()
    assert np.array_equal(ours, theirs[:, 0] + 1j * theirs[:, 1])


def test_hsvd_equals_quell_hsv(cli, example):
    path = example("cantilever/cantilever.json")
    theirs = cli.json("hsv", path)["hsv"]
    assert np.allclose(quell.hsvd(quell.load_model(path)), theirs, rtol=kSameRelative, atol=0)


@pytest.mark.parametrize("method", ["matchdc", "truncate"])
def test_balred_gives_the_clis_reduced_model(cli, example, method):
    path = example("cantilever/cantilever.json")
    status, _, err = cli("reduce", path, "--method", method, "--order", "4", "-o", "R.mat")
    assert status == 0, err
    theirs = quell.load_model(cli.cwd / "R.mat")
    ours = quell.balred(quell.load_model(path), 4, method=method)
    assert ours.nstates == theirs.nstates == 4
    # Balanced realizations are unique up to state signs: compare invariants.
    assert np.allclose(quell.hsvd(ours), quell.hsvd(theirs), rtol=1e-10, atol=0)
    w = np.logspace(1, 4, 50)
    assert np.allclose(quell.freqresp(ours, w), quell.freqresp(theirs, w), rtol=1e-10, atol=0)
