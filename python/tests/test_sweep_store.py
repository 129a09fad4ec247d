"""The result store of `quell sweep` read from Python's sqlite3 (docs/sweep-store.md): the swept
values and scalars as columns, the arrays as little-endian float64 BLOBs. Oracles: the modal
table's frequencies omega/2pi, and the CSV export of the same store. quell.study.sweep_report
against `quell sweep report` of the same store."""

from __future__ import annotations

import csv
import math
import sqlite3
import struct


def small_case(example) -> str:
    modes = example("cantilever/cantilever_modes.csv")
    return f"""title: small
model:
  source: {modes}
  zeta: 0.02
  inputs: [u=rot_L6]
  outputs: [y=tip_disp]
reduction: {{method: matchdc, order: 4, rigid: auto}}
controller: {{type: lqg, control_input: u, q_output: 1.0e7, r: 1, qn: 1, rn: 1.0e-10}}
disturbance: {{input: u, signal: uniform, amplitude: 10, hold: 0.01, dt: 5.0e-4, duration: 0.2,
  seed: 2026}}
vibration: {{fmin: 1, fmax: 1000, points: 50}}
"""


def doubles(blob: bytes) -> list[float]:
    return list(struct.unpack(f"<{len(blob) // 8}d", blob))


def test_store_reads_from_sqlite3(cli, example, tmp_path):
    (tmp_path / "small.yaml").write_text(small_case(example))
    status, _, err = cli("sweep", "small.yaml", "--over", "model.zeta=0.01,0.03", "-o", "s.db")
    assert status == 0, err
    status, _, err = cli("sweep", "export", "s.db", "--csv", "s.csv")
    assert status == 0, err

    with sqlite3.connect(tmp_path / "s.db") as db:
        meta = dict(db.execute("SELECT key, value FROM sweep"))
        assert meta["format"] == "quell sweep store 4"
        assert meta["points"] == "2"
        assert [p for (p,) in db.execute("SELECT path FROM variables ORDER BY position")] == [
            "model.zeta"]
        rows = db.execute('SELECT point, "model.zeta", modes, stable_on_full, frequencies_hz, hsv, '
                          "error FROM points ORDER BY point").fetchall()
    assert [(r[0], r[1]) for r in rows] == [(0, 0.01), (1, 0.03)]

    omega = [float(line.split(",")[3])
             for line in example("cantilever/cantilever_modes.csv").read_text().splitlines()[1:]]
    with open(tmp_path / "s.csv", newline="") as f:
        exported = list(csv.DictReader(f))
    for row, line in zip(rows, exported):
        _, zeta, modes, stable, frequencies, hsv, error = row
        assert error is None
        assert modes == 20 and stable == 1
        f_hz = doubles(frequencies)
        assert len(f_hz) == 20
        assert all(math.isclose(f, w / (2 * math.pi), rel_tol=1e-15) for f, w in zip(f_hz, omega))
        # the export holds the same doubles (shortest round-trip text)
        assert float(line["model.zeta"]) == zeta
        assert [float(line[f"frequencies_hz[{i + 1}]"]) for i in range(20)] == f_hz
        assert [float(line[f"hsv[{i + 1}]"]) for i in range(len(doubles(hsv)))] == doubles(hsv)


def test_python_sweep_gives_the_values_of_the_clis_store(cli, example, tmp_path):
    """quell.study.sweep on 2 threads against `quell sweep` on 1 and its CSV export: the same
    points, swept values and scalar columns (the export prints the shortest form that reads back
    as the same double; its rows are sorted by the swept values, which here is point order)."""
    import quell

    (tmp_path / "small.yaml").write_text(small_case(example))
    over = ["model.zeta=0.01,0.03", "controller.r=1,10"]
    args = [a for v in over for a in ("--over", v)]
    status, _, err = cli("sweep", "small.yaml", *args, "-o", "s.db", "--threads", "1")
    assert status == 0, err
    status, _, err = cli("sweep", "export", "s.db", "--csv", "s.csv")
    assert status == 0, err
    with open(tmp_path / "s.csv", newline="") as f:
        exported = list(csv.DictReader(f))

    seen = []
    result = quell.study.sweep(tmp_path / "small.yaml", over, threads=2,
                               progress=lambda done, total: seen.append((done, total)))
    assert len(result) == len(exported) == 4
    assert seen[-1] == (4, 4)
    assert [r["point"] for r in result.records] == [0, 1, 2, 3]
    for ours, theirs in zip(result.records, exported):
        for path in ("model.zeta", "controller.r"):
            assert ours["swept"][path] == float(theirs[path])
        for name in ("modes", "reduced_states", "stable_on_full", "gamma", "rms_closed",
                     "peak_effort"):
            if theirs[name] == "":
                assert ours[name] is None
            else:
                assert ours[name] == float(theirs[name])
    assert list(result.column("rms_closed")) == [r["rms_closed"] for r in result.records]


def test_python_sweep_names_a_bad_variable(example, tmp_path):
    import pytest
    import quell

    (tmp_path / "small.yaml").write_text(small_case(example))
    with pytest.raises(quell.InvalidArgument, match="model.nothing"):
        quell.study.sweep(tmp_path / "small.yaml", ["model.nothing=1,2"])


def test_sweep_report_equals_quell_sweep_report(cli, example, tmp_path):
    """quell.study.sweep_report of a store against `quell sweep report` of the same store (its
    results.json and figure data), and the worst rms_closed against the store's largest value
    read by sqlite3 (a second path)."""
    import json

    import pytest
    import quell

    (tmp_path / "small.yaml").write_text(small_case(example))
    status, _, err = cli("sweep", "small.yaml", "--over", "model.zeta=0.01,0.03", "--over",
                         "controller.r=1,10", "-o", "s.db")
    assert status == 0, err
    status, _, err = cli("sweep", "report", "s.db", "-o", "rep", "--effort-limit", "2.5")
    assert status == 0, err
    results = json.loads((tmp_path / "rep" / "results.json").read_text())

    r = quell.study.sweep_report(tmp_path / "s.db", tmp_path / "py", effort_limit=2.5)
    assert r.warnings == results["warnings"] and len(r.warnings) == 1  # gamma: an LQG case
    assert [f.quantity for f in r.figures] == [f["quantity"] for f in results["figures"]]
    for f, expected in zip(r.figures, results["figures"]):
        assert f.caption == expected["caption"]
        assert (tmp_path / "py" / f.file).exists()
        if expected["worst"] is None:
            assert f.worst is None
            continue
        assert f.worst.point == expected["worst"]["point"]
        assert f.worst.value == pytest.approx(expected["worst"]["value"], rel=1e-15)
        paths = [v["path"] for v in results["variables"]]  # the store's order
        assert dict(zip(paths, f.worst.swept)) == expected["worst"]["at"]
        assert f.worst_text == expected["worst"]["text"]
        csv_name = f.file.replace(".svg", ".csv")
        assert (tmp_path / "py" / csv_name).read_text() == (tmp_path / "rep" / csv_name).read_text()
    assert (tmp_path / "py" / "results.json").read_text() == (
        tmp_path / "rep" / "results.json").read_text()

    with sqlite3.connect(tmp_path / "s.db") as db:
        point, largest = db.execute(
            "SELECT point, rms_closed FROM points ORDER BY rms_closed DESC LIMIT 1").fetchone()
    worst = {f.quantity: f.worst for f in r.figures}["rms_closed"]
    assert (worst.point, worst.value) == (point, largest)

    with pytest.raises(quell.InvalidArgument, match="rms_clsoed"):
        quell.study.sweep_report(tmp_path / "s.db", tmp_path / "bad", quantities=["rms_clsoed"])
    with pytest.raises(quell.FileError, match="missing.db"):
        quell.study.sweep_report(tmp_path / "missing.db", tmp_path / "bad")
