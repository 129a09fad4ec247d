"""The thesis pipeline from a case file (docs/case-file.md), as `quell run` runs it.

    result = quell.study.run("examples/cantilever/case.yaml")
    result.reduction.tip_reduction_db, result.to_dict()["model"]

The numbers are those of results.json (docs/results-json.md); `out` also writes the report.
"""

from __future__ import annotations

import json
import os
from types import SimpleNamespace
from typing import Any, Callable, Optional

from . import _quell


def _namespace(value: Any) -> Any:
    if isinstance(value, dict):
        return SimpleNamespace(**{k: _namespace(v) for k, v in value.items()})
    if isinstance(value, list):
        return [_namespace(v) for v in value]
    return value


class StudyResult:
    """A study's result: each key of results.json as an attribute (nested keys as attributes
    too), `to_dict()` the whole document, `write_report(dir)` the report of `quell run`."""

    def __init__(self, result: "_quell.StudyResult") -> None:
        self._result = result
        self._dict = json.loads(result.results_json())
        for key, value in self._dict.items():
            setattr(self, key, _namespace(value))

    def to_dict(self) -> dict:
        return json.loads(json.dumps(self._dict))

    def write_report(self, out: "os.PathLike[str] | str") -> None:
        os.makedirs(out, exist_ok=True)
        self._result.write_report(os.fspath(out))


def run(case: "os.PathLike[str] | str", out: "Optional[os.PathLike[str] | str]" = None,
        progress: Optional[Callable[[int, int, str], None]] = None) -> StudyResult:
    """Runs the case file `case` (raises quell.FileError naming file:line:column of a bad case);
    writes the report into `out` when given; `progress(index, count, stage)` before each stage."""
    result = StudyResult(_quell.run_study(os.fspath(case), progress))
    if out is not None:
        result.write_report(out)
    return result


class SweepResult:
    """The records of a sweep, one dict per point in point order (the columns of `quell sweep
    export`, docs/sweep-store.md: point, swept {path: value}, the scalar columns (None where the
    case does not compute them), the array columns, tracked_kinds (list of str), error, seconds);
    `column(name)` one scalar column as a numpy array (NaN for None)."""

    def __init__(self, description: str, records: list) -> None:
        self.description = description
        self.records = records

    def __len__(self) -> int:
        return len(self.records)

    def column(self, name: str):
        import numpy as np

        if self.records and name not in self.records[0]:
            raise KeyError(f"sweep: no column '{name}' (columns: {', '.join(self.records[0])})")
        return np.array([np.nan if r[name] is None else r[name] for r in self.records], dtype=float)


def sweep(case: "os.PathLike[str] | str", over, samples: int = 0, seed: int = 1,
          threads: int = 1, progress: Optional[Callable[[int, int], None]] = None) -> SweepResult:
    """Runs the study of the case file at every point of the grid of `over` (a list of
    'PATH=a:step:b' or 'PATH=v1,v2,...', dotted case-file paths, as `quell sweep --over`), or at
    `samples` seeded random points in the ranges, on `threads` threads; the values per point are
    those `quell sweep` stores. `progress(done, total)` after each point. Raises
    quell.InvalidArgument / quell.FileError for a bad variable or value before any point runs."""
    description, records = _quell._sweep(os.fspath(case), list(over), samples, seed, threads,
                                         progress)
    return SweepResult(description, records)


def sweep_report(store: "os.PathLike[str] | str", out: "os.PathLike[str] | str",
                 quantities=(), effort_limit: Optional[float] = None) -> "_quell.SweepReport":
    """The report of the result store `store` (`quell sweep -o`) into `out` (made if missing),
    as `quell sweep report STORE -o OUT [--quantity Q ...] [--effort-limit L]`: one figure per
    quantity (empty: the default ones) and the modal map, results.json. Returns the
    SweepReport: `.figures` (`.quantity`, `.caption`, `.worst` (`.point .swept .value`) and
    `.worst_text`, the line the CLI prints), `.warnings`. Raises quell.InvalidArgument for an
    unknown quantity, quell.FileError for a bad store or gnuplot missing."""
    os.makedirs(out, exist_ok=True)
    return _quell.sweep_report(os.fspath(store), os.fspath(out), list(quantities), effort_limit)
