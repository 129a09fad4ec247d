"""Beam structures (docs/structure-format.md): read_structure(path) and assemble(structure);
configuration-dependent ones (docs/joint-coordinates.md) placed at a pose:

    s = quell.fem.read_structure("examples/two_link/structure.yaml")
    bent = quell.fem.at_pose(s, "q2=30deg")

and updated to measured frequencies (docs/update-targets.md):

    fit = quell.fem.update(s, "targets.yaml", [("materials.aluminium.E", 5e10, 9e10)])
"""

from ._quell import (FeModel, ParameterFit, Pose, Structure, TargetFit, UpdateResult, assemble,
                     at_pose, parse_pose, parse_pose_sweep, read_structure, update)

__all__ = ["FeModel", "ParameterFit", "Pose", "Structure", "TargetFit", "UpdateResult", "assemble",
           "at_pose", "parse_pose", "parse_pose_sweep", "read_structure", "update"]
