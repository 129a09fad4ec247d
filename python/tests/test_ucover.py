"""The cover of a set of plants (quell.ucover, MATLAB ucover; issue 19) against the closed form of
first-order plants, its M-Delta plant against the formula G0 + W Delta, and its errors."""

import numpy as np
import pytest

import quell

# The closed form and freqresp agree to rounding.
kRounding = 1e-12
kNominal, kPoles = 2.0, [1.0, 1.5, 3.0, 4.0]


def first_order(a):
    return quell.ss([[-a]], [[1.0]], [[1.0]], [[0.0]])


def test_additive_cover_of_first_order_plants_is_their_closed_form_error():
    """|1/(jw + a) - 1/(jw + a0)| = |a - a0| / (|jw + a| |jw + a0|), its max over the members the
    envelope; |W| covers it on the grid."""
    c = quell.ucover(first_order(kNominal), [first_order(a) for a in kPoles], order=2)
    w = np.asarray(c.frequency)
    expected = np.max([abs(a - kNominal) / np.sqrt((w**2 + a**2) * (w**2 + kNominal**2))
                       for a in kPoles], axis=0)
    assert np.asarray(c.envelope) == pytest.approx(expected, rel=kRounding)
    W = np.abs(np.asarray(quell.freqresp(c.W, w))).reshape(-1)
    assert np.all(W >= expected * (1 - kRounding))
    assert c.min_ratio == pytest.approx(1.0, rel=kRounding)
    assert c.kind == "additive" and c.W.nstates <= 2


def test_cover_plant_closed_by_a_constant_delta_is_the_nominal_plus_w_delta():
    c = quell.ucover(first_order(kNominal), [first_order(1.0)], kind="input", order=1)
    m = quell.cover_plant(first_order(kNominal), c)
    assert m.blocks == "1,1"
    delta, w = 0.4, np.array([0.0, 1.0, 7.0])
    P = m.P
    G0 = np.asarray(quell.freqresp(first_order(kNominal), w)).reshape(-1)
    Wjw = np.asarray(quell.freqresp(c.W, w)).reshape(-1)
    Pjw = np.asarray(quell.freqresp(P, w))
    # Fu(P, delta) = P_yu + P_yw delta (1 - P_zw delta)^-1 P_zu at each frequency.
    Pk = Pjw.reshape(len(w), 2, 2)
    upper = Pk[:, 1, 1] + Pk[:, 1, 0] * delta / (1 - Pk[:, 0, 0] * delta) * Pk[:, 0, 1]
    assert upper == pytest.approx(G0 * (1 + Wjw * delta), rel=kRounding)


def test_a_member_of_other_sizes_is_named():
    two = quell.ss(-np.eye(2), np.eye(2), np.eye(2), np.zeros((2, 2)))
    with pytest.raises(quell.InvalidArgument, match="member 0 has 2 inputs and 2 outputs"):
        quell.ucover(first_order(kNominal), [two])
    with pytest.raises(quell.InvalidArgument, match="order is -1"):
        quell.ucover(first_order(kNominal), [first_order(1.0)], order=-1)
    with pytest.raises(quell.InvalidArgument, match="kind 'relative'"):
        quell.ucover(first_order(kNominal), [first_order(1.0)], kind="relative")
