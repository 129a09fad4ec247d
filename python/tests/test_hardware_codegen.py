"""quell.hardware (the sampled loop with the hardware) and quell.codegen (C99, the float32
bound, the fixed-point code and its scaling) against the CLI on the same files: `quell loop
--actuators --delay --json` and `quell codegen --target c99 [--fixed-point] --json` with its
written files. Oracle: the CLI's results (the same library calls behind the same options), plus
a hand simulation of the saturated loop."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import quell

# x' = -2x + u + d, y = x; the discrete controller u = -5 y at Ts = 0.01 s; an ideal +-0.3
# (tests/cli/test_cli_loop.cpp's sampled loop).
PLANT = """{"A": [[-2]], "B": [[1, 1]], "C": [[1]], "D": [[0, 0]], "Ts": 0,
  "InputName": ["u", "d"], "OutputName": ["x"]}"""
GAIN = """{"A": [], "B": [], "C": [], "D": [[-5]], "Ts": 0.01,
  "InputName": ["x"], "OutputName": ["u"]}"""
ACTUATORS = "actuators:\n  - {control: u, limit: 0.3}\n"
TS = 0.01
DELAY_SAMPLES = 2  # --delay 0.02 s at Ts = 0.01 s
# A filtered velocity feedback, pole -100 rad/s (tests/cli/test_cli_codegen.cpp).
DAMPING = """{"A": -100, "B": 1, "C": 50000, "D": -500, "InputName": ["tip"],
  "OutputName": ["u"]}"""

kSameCall = 1e-12   # the CLI prints 17 digits of the same computation: rounding of the text only
kHandTol = 1e-12    # the hand recurrence and the loop differ by rounding only


def _square_step() -> np.ndarray:
    """d = +1 for 150 samples, then -1."""
    return np.where(np.arange(300) < 150, 1.0, -1.0).reshape(-1, 1)


def _write_loop_files(directory):
    (directory / "plant.json").write_text(PLANT)
    (directory / "K.json").write_text(GAIN)
    (directory / "actuators.yaml").write_text(ACTUATORS)
    d = _square_step()
    rows = "\n".join(f"{TS * k!r},{float(v)!r}" for k, v in enumerate(d[:, 0]))
    (directory / "d.csv").write_text("t,d\n" + rows + "\n")
    return d


def _assert_same(actual, expected, path=""):
    if isinstance(expected, dict):
        assert actual.keys() == expected.keys(), path
        for key in expected:
            _assert_same(actual[key], expected[key], f"{path}.{key}")
    elif isinstance(expected, list):
        assert len(actual) == len(expected), path
        for index, (a, e) in enumerate(zip(actual, expected)):
            _assert_same(a, e, f"{path}[{index}]")
    elif isinstance(expected, float):
        assert math.isclose(actual, expected, rel_tol=kSameCall, abs_tol=kSameCall), path
    else:
        assert actual == expected, path


def test_hardware_loop_equals_quell_loop_with_actuators_and_delay(cli):
    d = _write_loop_files(cli.cwd)
    expected = cli.json("loop", "plant.json", "K.json", "--disturbance", "d.csv", "--actuators",
                        "actuators.yaml", "--delay", str(DELAY_SAMPLES * TS))
    plant = quell.load_model(cli.cwd / "plant.json")
    K = quell.load_model(cli.cwd / "K.json")
    loop = quell.hardware.HardwareLoop(
        plant, ["d"], ["u"], ["x"], Ts=TS,
        actuators=quell.hardware.read_actuators(str(cli.cwd / "actuators.yaml")),
        delay_samples=DELAY_SAMPLES)
    result = loop.run(K, d)
    assert expected.pop("Ts") == TS
    assert expected.pop("delay_samples") == DELAY_SAMPLES
    _assert_same(result.to_dict(), expected)
    assert result.actuators[0].feasible is False
    assert result.control_names == ["u"] and result.performance_names == ["x"]


def test_hardware_loop_matches_a_hand_simulation_of_the_saturated_loop():
    # Oracle: x[k+1] = Phi x + Gamma (u + d), Phi = exp(-2 Ts), Gamma = (1 - Phi)/2,
    # u = clamp(-5 x, +-0.3) (no delay), written out here.
    plant = quell.ss([[-2.0]], [[1.0, 1.0]], [[1.0]], 0, inputs=["u", "d"], outputs=["x"])
    K = quell.ss(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[-5.0]], dt=TS,
                 inputs=["x"], outputs=["u"])
    loop = quell.hardware.HardwareLoop(plant, ["d"], ["u"], ["x"], Ts=TS,
                                       actuators=[quell.hardware.ActuatorSpec("u", limit=0.3)])
    d = _square_step()
    r = loop.run(K, d)
    phi = math.exp(-2.0 * TS)
    gamma = (1.0 - phi) / 2.0
    x = 0.0
    for k in range(len(d)):
        u = min(max(-5.0 * x, -0.3), 0.3)
        assert abs(r.performance[k, 0] - x) <= kHandTol
        assert abs(r.applied[k, 0] - u) <= kHandTol
        assert abs(r.requested[k, 0] + 5.0 * x) <= kHandTol
        x = phi * x + gamma * (u + d[k, 0])
    assert r.t[1] == pytest.approx(TS, rel=kHandTol)
    assert loop.sampled_plant.dt == TS


def test_hardware_loop_bad_input_names_it():
    plant = quell.ss([[-2.0]], [[1.0, 1.0]], [[1.0]], 0, inputs=["u", "d"], outputs=["x"])
    with pytest.raises(quell.InvalidArgument, match="tau9"):
        quell.hardware.HardwareLoop(plant, ["d"], ["u"], ["x"], Ts=TS,
                                    actuators=[quell.hardware.ActuatorSpec("tau9", limit=1.0)])
    with pytest.raises(quell.InvalidArgument, match="nope"):
        quell.hardware.HardwareLoop(plant, ["d"], ["nope"], ["x"], Ts=TS)


def test_actuator_file_with_motors(example):
    actuators = quell.hardware.read_actuators(str(example("five_dof/actuators.yaml")))
    assert [a.control for a in actuators] == ["m2", "m3"]
    assert all(a.has_motor for a in actuators)
    assert [a.rate_output for a in actuators] == ["m2_rate", "m3_rate"]
    with pytest.raises(quell.FileError, match="missing.yaml"):
        quell.hardware.read_actuators("missing.yaml")


@pytest.mark.parametrize("realization", ["modal", "balanced"])
def test_codegen_equals_quell_codegen(cli, realization):
    (cli.cwd / "K.json").write_text(DAMPING)
    report = cli.json("codegen", "K.json", "--ts", "0.001", "--target", "c99", "--prefix", "damp",
                      "--saturation", "200", "--realization", realization, "-o", "gen")
    K = quell.load_model(cli.cwd / "K.json")
    code, bound = quell.codegen.c99(K, Ts=0.001, prefix="damp", realization=realization,
                                    saturation=200, description="K.json")
    assert code.header == (cli.cwd / "gen" / "damp.h").read_text()
    assert code.source == (cli.cwd / "gen" / "damp.c").read_text()
    assert code.states == report["states"]
    assert code.multiply_adds == report["multiply_adds_per_step"]
    assert code.flops == report["flops_per_step"]
    assert code.multiply_adds_needed == report["multiply_adds_needed"]
    assert code.warnings == report["warnings"]
    assert bound.horizon == report["float32_error_bound_horizon_samples"]
    assert math.isclose(bound.bound, report["float32_error_bound"], rel_tol=kSameCall)


def test_codegen_realization_and_its_errors():
    K = quell.ss([[-100.0]], [[1.0]], [[50000.0]], [[-500.0]])
    r = quell.codegen.realize_controller(K, Ts=0.001)
    # Oracle: tustin of a first-order pole p, z = (1 + p Ts/2)/(1 - p Ts/2).
    assert r.controller.A[0, 0] == pytest.approx((1 - 0.05) / (1 + 0.05), rel=kSameCall)
    assert r.form == "modal" and r.blocks == [1] and r.integrating == [False]
    with pytest.raises(quell.InvalidArgument, match="0.0314"):
        quell.codegen.realize_controller(K, Ts=0.05)  # Nyquist: Ts < pi/100 s
    with pytest.raises(quell.InvalidArgument, match="prefix"):
        quell.codegen.emit_c99(r, prefix="2bad")


# Two measurements, two states (poles -100 and -300 rad/s), one command.
TWO_INPUT = """{"A": [[-100, 0], [0, -300]], "B": [[1, 0], [0, 1]], "C": [[50000, 20000]],
  "D": [[-500, -100]], "InputName": ["tip", "root"], "OutputName": ["u"]}"""


@pytest.mark.parametrize("fmt,headroom,input_range", [("q15", None, None),
                                                      ("q31", "2", ["0.5", "3"]),
                                                      ("q15", "1.5", ["4"])])
def test_fixed_point_equals_quell_codegen_fixed_point(cli, fmt, headroom, input_range):
    (cli.cwd / "K.json").write_text(TWO_INPUT)
    options = ["--fixed-point", fmt]
    if headroom is not None:
        options += ["--headroom", headroom]
    if input_range is not None:
        options += ["--input-range", *input_range]
    report = cli.json("codegen", "K.json", "--ts", "0.001", "--target", "c99", "--prefix", "fx",
                      "--saturation", "200", *options, "-o", "gen")
    K = quell.load_model(cli.cwd / "K.json")
    code, scaling = quell.codegen.fixed_point(
        K, Ts=0.001, format=fmt, headroom=float(headroom or 1),
        input_range=None if input_range is None else [float(r) for r in input_range],
        prefix="fx", saturation=200, description="K.json")
    assert code.header == (cli.cwd / "gen" / "fx.h").read_text()
    assert code.source == (cli.cwd / "gen" / "fx.c").read_text()
    assert code.precision == fmt
    f = report["fixed_point"]
    assert scaling.format == f["format"] and scaling.fraction_bits == f["fraction_bits"]
    assert scaling.state_exponent == f["state_exponents"]
    assert scaling.input_exponent == f["input_exponents"]
    assert scaling.output_exponent == f["output_exponents"]
    assert scaling.state_shift == f["state_shifts"]
    assert scaling.output_shift == f["output_shifts"]
    assert scaling.horizon == f["headroom_horizon_samples"]
    assert math.isclose(scaling.bound, f["error_bound"], rel_tol=kSameCall)
    # Oracle for the scaling's meaning: one integer unit of y_l is 2^(e_l - F).
    assert np.array_equal(code.input_lsb,
                          np.ldexp(1.0, np.array(scaling.input_exponent) - scaling.fraction_bits))
    assert scaling.A.dtype == np.int64 and scaling.A.shape == (2, 2)


def test_fixed_point_errors_name_the_input():
    K = quell.ss([[-100.0]], [[1.0]], [[50000.0]], [[-500.0]])
    with pytest.raises(quell.InvalidArgument, match="q15"):
        quell.codegen.fixed_point(K, Ts=0.001, format="q7")
    with pytest.raises(quell.InvalidArgument, match="headroom"):
        quell.codegen.fixed_point(K, Ts=0.001, headroom=0.5)
    integrator = quell.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]])
    with pytest.raises(quell.InvalidArgument):
        quell.codegen.fixed_point(integrator, Ts=0.001)
