"""Beam structures (docs/structure-format.md): read_structure(path) and assemble(structure);
configuration-dependent ones (docs/joint-coordinates.md) placed at a pose:

    s = quell.fem.read_structure("examples/two_link/structure.yaml")
    bent = quell.fem.at_pose(s, "q2=30deg")
"""

from ._quell import (FeModel, Pose, Structure, assemble, at_pose, parse_pose, parse_pose_sweep,
                     read_structure)

__all__ = ["FeModel", "Pose", "Structure", "assemble", "at_pose", "parse_pose",
           "parse_pose_sweep", "read_structure"]
