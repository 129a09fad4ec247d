"""The thesis's 5-DOF arm (Appendix M) as a study: examples/five_dof/case.yaml run by the library
(quell.study.run, the pipeline of `quell run`): the 60-state modal model, its 10-state BMDC
model against the Newmark reference (thesis Table 3.6), the H-infinity controller on the joint-2
and joint-3 moments (thesis section 4.5), and the sampled loop with the stepper motors
(thesis chapter 5).

    python examples/python/five_dof_study.py [-o OUT] [--case CASE]

writes the study's report into OUT/report (report.html, results.json, the CSV series), the
figures OUT/five_dof_study.png (the models against the reference, open and closed loop, the
motor torques against their limit, the disturbance gain over frequency) and the summary
OUT/five_dof_study.json, and prints the summary.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import quell  # noqa: E402

CASE = Path(__file__).resolve().parents[1] / "five_dof" / "case.yaml"


def series(path: Path) -> tuple[list[str], np.ndarray]:
    """The header and the columns (one row per sample) of a report CSV file."""
    with path.open() as f:
        header = f.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def summary_of(result: quell.study.StudyResult) -> dict:
    """The numbers a reader acts on, from the study's result (results.json's keys)."""
    controller = result.controller
    return {
        "states": result.model.states,
        "reduced_states": result.reduction.order,
        "normalized_rms": {row.model: row.normalized_rms
                           for row in result.comparison.normalized_rms},
        "gamma": controller.gamma,
        "stable_on_full": controller.stable_on_full,
        "reduction_db": controller.reduction_db,
        "peak_open": controller.peak_open,
        "peak_closed": controller.peak_closed,
        "motors": {a.control: {"feasible": a.feasible, "peak_request": a.peak_request,
                               "peak_applied": a.peak_applied}
                   for a in result.hardware.actuators},
    }


def main() -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--out", type=Path, default=Path("out/python"))
    parser.add_argument("--case", type=Path, default=CASE)
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    report = args.out / "report"

    result = quell.study.run(args.case, out=report,
                             progress=lambda i, n, stage: print(f"[{i}/{n}] {stage}"))
    summary = summary_of(result)

    fig, axes = plt.subplots(4, 1, figsize=(8, 13))
    header, models = series(report / "responses.csv")
    for column in range(1, len(header)):
        axes[0].plot(models[:, 0], 1e3 * models[:, column], label=header[column], lw=0.8)
    axes[0].set(xlabel="time t [s]", ylabel="tip displacement [mm]",
                title="the models against the Newmark reference (thesis Table 3.6)")
    axes[0].legend()
    header, loops = series(report / "loops.csv")
    for name in ("FOL", "FCL"):
        column = header.index(name)
        axes[1].plot(loops[:, 0], 1e3 * loops[:, column], label=name, lw=0.8)
    axes[1].set(xlabel="time t [s]", ylabel="relative tip displacement [mm]",
                title="full plant, open (FOL) and H-infinity closed loop (FCL)")
    axes[1].legend()
    header, effort = series(report / "hardware_effort.csv")
    for column, name in enumerate(header):
        if name.startswith(("requested", "applied")):
            axes[2].plot(effort[:, 0], effort[:, column], label=name, lw=0.8)
    limit = header.index(next(n for n in header if n.startswith("+limit")))
    axes[2].plot(effort[:, 0], effort[:, limit], "k:", label="motor limit")
    axes[2].plot(effort[:, 0], -effort[:, limit], "k:")
    axes[2].set(xlabel="time t [s]", ylabel="joint torque [N m]", yscale="symlog",
                title="the sampled loop with the stepper motors")
    axes[2].legend(fontsize="small")
    header, harmonic = series(report / "harmonic.csv")
    for column in range(1, len(header)):
        axes[3].semilogx(harmonic[:, 0], harmonic[:, column], label=header[column])
    axes[3].set(xlabel="frequency f [Hz]", ylabel="|tip_rel / d| [dB re 1 m/N]")
    axes[3].legend()
    fig.tight_layout()
    fig.savefig(args.out / "five_dof_study.png", dpi=100)
    (args.out / "five_dof_study.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))
    return summary


if __name__ == "__main__":
    main()
