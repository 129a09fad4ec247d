"""Fixtures of the pytest suite of the Python package: the repository's example files and the
quell CLI of the same build (QUELL_CLI), whose results the bindings must reproduce."""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("QUELL_SOURCE_DIR", Path(__file__).resolve().parents[2]))


class Cli:
    """Runs `quell ARGS` in a directory; returns (status, stdout, stderr)."""

    def __init__(self, binary: str, cwd: Path):
        self.binary = binary
        self.cwd = cwd

    def __call__(self, *args: str):
        run = subprocess.run([self.binary, *map(str, args)], cwd=self.cwd, capture_output=True,
                             text=True, check=False)
        return run.returncode, run.stdout, run.stderr

    def json(self, *args: str):
        status, out, err = self(*args, "--json")
        assert status == 0, err
        return json.loads(out)


@pytest.fixture
def cli(tmp_path: Path) -> Cli:
    binary = os.environ.get("QUELL_CLI")
    if not binary:
        pytest.skip("QUELL_CLI (the quell binary of this build) is not set")
    return Cli(binary, tmp_path)


@pytest.fixture
def example():
    """The path of a file under examples/."""
    return lambda relative: SOURCE_DIR / "examples" / relative


# The 2L2JM's mixed-sensitivity weights and plant channels of tests/cli/test_cli_hinf.cpp.
WEIGHTS = ["--ws", "1000,10,0.1", "--wu", "0.01", "--noise", "1e-3"]
TWO_LINK_INPUTS = ["--inputs", "tau1=hinge_rot", "d=L6_disp:disturbance", "tau2=middle_rot",
                   "--outputs", "tip=tip_disp"]


@pytest.fixture
def two_link_plant(cli, example):
    """G.mat (the 40-state 2L2JM with a rigid mode, as tests/cli/test_cli_hinf.cpp) and P.mat
    (its augw plant: 1 measurement, 2 controls), in the CLI's directory."""
    table = example("two_link/twolink_modes.csv")
    status, _, err = cli("ss", table, *TWO_LINK_INPUTS, "-o", "G.mat")
    assert status == 0, err
    status, _, err = cli("augw", "G.mat", *WEIGHTS, "-o", "P.mat")
    assert status == 0, err
    return cli.cwd
