"""examples/python/ run as a user runs them. Oracle for the 2L2JM H-infinity design: the thesis's
target (tip within +-4 mm, torques within +-2 N m, thesis section 4.4) on the FULL 40-state
plant, which the design model (16-state BMDC) does not contain, and the figure on disk. Oracle
for the 5-DOF study: `quell run` on the same case file (results.json), and the figure on disk."""

import json
import math
import subprocess
import sys

from conftest import SOURCE_DIR

kTipTargetMm = 4.0    # the thesis's +-4 mm
kTorqueLimitNm = 2.0  # the thesis's +-2 N m


def test_two_link_hinf_design_meets_the_thesis_target(tmp_path):
    script = SOURCE_DIR / "examples" / "python" / "two_link_hinf.py"
    run = subprocess.run([sys.executable, str(script), "-o", str(tmp_path)], capture_output=True,
                         text=True, check=False)
    assert run.returncode == 0, run.stderr
    summary = json.loads((tmp_path / "two_link_hinf.json").read_text())
    assert summary["full_loop_stable"]
    assert summary["peak_tip_closed_mm"] < kTipTargetMm < summary["peak_tip_open_mm"]
    assert max(summary["peak_torques_Nm"]) < kTorqueLimitNm
    figure = tmp_path / "two_link_hinf.png"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


kSameRun = 1e-9  # the study is seeded: the script and the CLI differ by rounding only
kMotorLimitNm = 700.0  # examples/motors/mst342c02.yaml: Table 5.1's largest 7.00 N m x 100:1


def test_five_dof_study_equals_the_cli_and_shows_the_motor_limit(cli, tmp_path):
    case = SOURCE_DIR / "examples" / "five_dof" / "case.yaml"
    script = SOURCE_DIR / "examples" / "python" / "five_dof_study.py"
    run = subprocess.run([sys.executable, str(script), "-o", str(tmp_path / "py")],
                         capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    summary = json.loads((tmp_path / "py" / "five_dof_study.json").read_text())
    status, _, err = cli("run", case, "-o", tmp_path / "cli")
    assert status == 0, err
    expected = json.loads((tmp_path / "cli" / "results.json").read_text())
    assert summary["states"] == expected["model"]["states"] == 60
    assert summary["reduced_states"] == expected["reduction"]["order"] == 10
    for row in expected["comparison"]["normalized_rms"]:
        assert math.isclose(summary["normalized_rms"][row["model"]], row["normalized_rms"],
                            rel_tol=kSameRun)
    for key in ("gamma", "reduction_db", "peak_open", "peak_closed"):
        assert math.isclose(summary[key], expected["controller"][key], rel_tol=kSameRun), key
    assert summary["stable_on_full"] == expected["controller"]["stable_on_full"]
    for actuator in expected["hardware"]["actuators"]:
        motor = summary["motors"][actuator["control"]]
        assert motor["feasible"] == actuator["feasible"]
        assert math.isclose(motor["peak_request"], actuator["peak_request"], rel_tol=kSameRun)
        # The controller asks more than the motors can give (the report's summary says so).
        assert motor["peak_request"] > kMotorLimitNm >= motor["peak_applied"]
    figure = tmp_path / "py" / "five_dof_study.png"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "py" / "report" / "report.html").exists()
