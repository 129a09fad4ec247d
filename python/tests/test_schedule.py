"""quell.schedule against the schedule file of `quell schedule -o` (the q2 x q3 schedule of
examples/three_link, tests/cli/test_cli_schedule_codegen.cpp). Oracles: at a grid point the
scheduled controller is the observer-based controller of that point's design, built here by hand
(A - B K - L C + L D K, L, -K, 0: MATLAB's lqgreg); in the middle of a cell the observer of the
four corners' mean plant and gains (bilinear weights 1/4); the sampled schedule at a grid point
the zoh of the point's controller (quell.c2d)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import quell

THREE_LINK = ["--inputs", "tau1=joint1:rz", "tau2=torque(link2@0:rz,joint2:rz)",
              "tau3=torque(link3@0:rz,joint3:rz)", "--outputs", "tip:uy", "joint1:rz",
              "link2@0:rz", "link3@0:rz", "--zeta", "0.005", "--q-output", "1e4", "--rn", "1e-6",
              "--modes", "7", "--design-modes", "7", "--poses", "q2=0:15:30deg", "--poses",
              "q3=0:15:15deg", "--between", "1"]
kSame = 1e-12  # the same operations on the same doubles: rounding only


@pytest.fixture
def schedule_file(cli, example):
    status, _, err = cli("schedule", example("three_link/structure.yaml"), *THREE_LINK,
                         "-o", "s.json")
    assert status == 0, err
    return cli.cwd / "s.json"


def _observer(A, B, C, D, K, L):
    """The observer-based controller x' = A x + B u + L (y - C x - D u), u = -K x."""
    return A - B @ K - L @ C + L @ D @ K, L, -K


def _assert_close(actual, expected, tol=kSame):
    actual, expected = np.asarray(actual), np.asarray(expected)
    assert actual.shape == expected.shape
    assert np.max(np.abs(actual - expected)) <= tol * max(1.0, np.max(np.abs(expected)))


def test_controller_at_a_grid_point_is_that_points_design(schedule_file):
    s = quell.schedule.read_schedule(schedule_file)
    assert s.grid.variables == ["q2", "q3"] and s.grid.points == 6
    assert s.grid.values[0] == pytest.approx([0, math.pi / 12, math.pi / 6], rel=1e-15)
    assert len(s.plants) == len(s.K) == len(s.L) == 6
    for point in range(s.grid.points):
        P = s.plants[point]
        K = quell.schedule.scheduled_controller_at(s, s.grid.point(point))
        A, B, C = _observer(P.A, P.B, P.C, P.D, s.K[point], s.L[point])
        _assert_close(K.A, A)
        _assert_close(K.B, B)
        _assert_close(K.C, C)
        _assert_close(K.D, np.zeros((P.ninputs, P.noutputs)))
        assert K.input_labels == P.output_labels and K.output_labels == P.input_labels


def test_controller_in_a_cell_interpolates_plant_and_gains(schedule_file):
    s = quell.schedule.read_schedule(schedule_file)
    q2, q3 = s.grid.values
    middle = [(q2[0] + q2[1]) / 2, (q3[0] + q3[1]) / 2]
    corners = [0, 1, 2, 3]  # (q2[0], q3[0]), (q2[0], q3[1]), (q2[1], q3[0]), (q2[1], q3[1])
    assert [s.grid.point(c) for c in corners] == [[q2[0], q3[0]], [q2[0], q3[1]],
                                                  [q2[1], q3[0]], [q2[1], q3[1]]]
    mean = lambda xs: sum(xs) / 4  # noqa: E731
    A, B, C = _observer(mean([s.plants[c].A for c in corners]),
                        mean([s.plants[c].B for c in corners]),
                        mean([s.plants[c].C for c in corners]),
                        mean([s.plants[c].D for c in corners]),
                        mean([s.K[c] for c in corners]), mean([s.L[c] for c in corners]))
    K = quell.schedule.scheduled_controller_at(s, middle)
    _assert_close(K.A, A, 1e-10)
    _assert_close(K.B, B, 1e-10)
    _assert_close(K.C, C, 1e-10)


def test_sampled_schedule_at_a_grid_point_is_the_zoh_of_its_controller(schedule_file):
    s = quell.schedule.read_schedule(schedule_file)
    d = quell.schedule.discretize_schedule(s, 1e-3)
    assert len(d.controllers) == 6 and d.grid.variables == s.grid.variables
    point = 4
    values = s.grid.point(point)
    Kd = quell.schedule.discrete_controller_at(d, values)
    expected = quell.c2d(quell.schedule.scheduled_controller_at(s, values), 1e-3, "zoh")
    assert Kd.dt == 1e-3
    for name in "ABCD":
        _assert_close(getattr(Kd, name), getattr(expected, name), 1e-10)


def test_schedule_errors_name_the_input(schedule_file, tmp_path):
    s = quell.schedule.read_schedule(schedule_file)
    with pytest.raises(quell.InvalidArgument, match="q3"):
        quell.schedule.scheduled_controller_at(s, [0.1, 1.0])  # q3 grid [0, 15 deg]
    with pytest.raises(quell.FileError, match="missing.json"):
        quell.schedule.read_schedule(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text('{"format": "other"}')
    with pytest.raises(quell.FileError, match="bad.json"):
        quell.schedule.read_schedule(tmp_path / "bad.json")
