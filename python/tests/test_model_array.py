"""Uncertain model arrays from Python (issue 19): the series-spring chain of
tests/robust/series_spring_chain.hpp at several k01 (a stiffness the LFT does not carry), k0 in
[50, 150] uncertain, under u = 20 x2: stable iff k0 > k0* = 1/(1/20 - 1/k01 - 1/150), the margin
(100 - k0*)/50, against the CLI of the same build on the same data."""

import json

import numpy as np
import pytest
import scipy.sparse as sp

import quell

kMargin = 1e-6  # the exact mu at w = 0 (a real 1x1 M(0))
kGain = 20.0


def chain_matrices(k0, k01):
    K = np.array([[k0 + k01, -k01, 0.0], [-k01, k01 + 150.0, -150.0], [0.0, -150.0, 150.0]])
    M = np.eye(3)
    return M, 0.05 * M + 2e-3 * K, K


def chain(k01, parameters=True):
    M, C, K = chain_matrices(100.0, k01)
    F = np.array([[0.0], [0.0], [1.0]])
    Cd = np.array([[0.0, 0.0, 1.0]])
    k0 = [quell.spring(quell.ureal("k0", 100, 50, 150), 0, -1, 3)] if parameters else []
    return quell.uncertain_second_order(sp.csc_matrix(M), sp.csc_matrix(C), sp.csc_matrix(K), F,
                                        Cd, k0)


def critical(k01):
    return 1.0 / (1.0 / kGain - 1.0 / k01 - 1.0 / 150.0)


def rightmost(k0, k01):
    M, C, K = chain_matrices(k0, k01)
    Kcl = K.copy()
    Kcl[2, 2] -= kGain
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Kcl, -C]])
    return np.linalg.eigvals(A).real.max()


def test_an_array_over_a_stiffness_the_lft_does_not_carry(cli):
    k01 = [200.0, 60.0, 25.0]
    array = quell.model_array([chain(k) for k in k01], ["k01"], [[k] for k in k01])
    K = quell.gain(np.array([[-kGain]]))
    r = quell.robstab_plant(array, K, threads=2)
    for i in range(2):
        exact = (100.0 - critical(k01[i])) / 50.0
        assert r.members[i].robust.margin.upper == pytest.approx(exact, rel=kMargin)
    # k01 = 25: k0* = 300 above the nominal 100, reported with its rightmost pole.
    assert r.members[2].robust is None
    assert r.members[2].rightmost_pole.real == pytest.approx(rightmost(100.0, 25.0), rel=1e-9)
    assert r.worst == 2 and r.lower == 0.0
    # The pooled Monte Carlo is the sum of the members' own runs.
    pooled = quell.monte_carlo(array, K, samples=50, seed=3, scale=2.0)
    own = [quell.monte_carlo(m, K, samples=50, seed=3, scale=2.0).stable_count
           for m in array.members]
    assert pooled.stable_count == sum(own) and pooled.samples == 150
    # The CLI on the same data: the same margins.
    for name, k in (("a.json", 200.0), ("b.json", 60.0)):
        M, C, Kmat = chain_matrices(100.0, k)
        (cli.cwd / name).write_text(json.dumps({"M": M.tolist(), "C": C.tolist(),
                                                "K": Kmat.tolist(), "F": [[0], [0], [1]],
                                                "Cd": [[0, 0, 1]]}))
    quell.save_model(K, cli.cwd / "K.mat")
    theirs = cli.json("robstab", "a.json", "b.json", "--controller", "K.mat", "--param",
                      "spring,k0,100,50,150,0,-1")
    for i in range(2):
        assert theirs["members"][i]["upper"] == pytest.approx(r.members[i].robust.margin.upper,
                                                              rel=1e-12)


def test_plain_plants_are_checked_by_their_poles():
    k0 = [100.0, 20.0]
    plants = []
    for k in k0:
        M, C, Kmat = chain_matrices(k, 200.0)
        F, Cd = np.array([[0.0], [0.0], [1.0]]), np.array([[0.0, 0.0, 1.0]])
        plants.append(quell.uncertain_second_order(
            sp.csc_matrix(M), sp.csc_matrix(C), sp.csc_matrix(Kmat), F, Cd, []).P)
    r = quell.robstab_plant(quell.plant_array(plants), quell.gain(np.array([[-kGain]])))
    assert r.members[0].robust.margin.lower == float("inf")
    assert r.members[1].robust is None  # k0 = 20 < k0* = 26.087
    for i, k in enumerate(k0):
        assert r.members[i].rightmost_pole.real == pytest.approx(rightmost(k, 200.0), rel=1e-9)


def test_members_of_another_uncertainty_are_one_clear_error():
    other = quell.uncertain_second_order(
        sp.identity(3, format="csc"), sp.identity(3, format="csc"), sp.identity(3, format="csc"),
        np.array([[0.0], [0.0], [1.0]]), np.array([[0.0, 0.0, 1.0]]),
        [quell.spring(quell.ureal("k0", 100, 40, 150), 0, -1, 3)])
    with pytest.raises(quell.InvalidArgument, match="member 1 has another uncertainty"):
        quell.model_array([chain(200.0), other])
