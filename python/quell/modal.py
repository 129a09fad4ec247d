"""Modal analysis and modal state-space models (thesis section 3.3).

    s = quell.fem.read_structure("examples/two_link/structure.yaml")
    fe = quell.fem.assemble(s)
    modes = quell.modal.analysis(fe, modes=8)
    rows = quell.modal.model(modes, fe, ["tip:uy", "joint1:rz"])
    plant = quell.modal.state_space(rows, ["tau=joint1:rz"], ["y=tip:uy"], zeta=5e-5).sys
"""

from __future__ import annotations

import numpy as _np

from . import _quell
from ._quell import (ModalModel, ModalPlant, ModalSolution, ModeTracking, TrackedPose,
                     read_modal_table, track_modes)
from ._quell import modal_model as _modal_model

__all__ = ["ModalModel", "ModalPlant", "ModalSolution", "ModeTracking", "TrackedPose", "analysis",
           "model", "read_table", "track_modes",
           "state_space"]


def analysis(structure, modes: int = 0, method: str = "automatic") -> ModalSolution:
    """The lowest `modes` modes (0: all) of a quell.fem.FeModel or quell.fem.Structure (assembled
    first), mass-normalized, rigid-body modes first at w = 0."""
    fe = structure if isinstance(structure, _quell.FeModel) else _quell.assemble(structure)
    return _quell.modal_analysis(fe, modes, method)


def model(solution, fe=None, dofs=(), modes: int = 0) -> ModalModel:
    """The mode rows at the named DOFs: of a ModalSolution of the FeModel `fe`, or of an imported
    ModalModel (a table; then `fe` is not given and `modes` > 0 keeps the lowest modes)."""
    if isinstance(solution, ModalModel):
        return _quell.modal_table_rows(solution, list(dofs), modes)
    return _modal_model(solution, fe, list(dofs))


def read_table(path, dofs=()) -> ModalModel:
    """A modal table (CSV, docs/modal-import.md); dofs 'NAME=COLUMN' or 'COLUMN' (empty: all)."""
    return read_modal_table(path, list(dofs))


def state_space(modal: ModalModel, inputs, outputs, zeta=5e-5) -> ModalPlant:
    """The modal state-space model of thesis eqs. 3-32 to 3-35 (ModalPlant; its .sys is the
    StateSpace): inputs such as 'u=tip:uy' or 'base(uy):disturbance', outputs such as
    'y=tip:uy:acc', zeta one damping ratio or one per mode."""
    return _quell.modal_state_space(modal, list(inputs), list(outputs),
                                    _np.atleast_1d(_np.asarray(zeta, dtype=float)))
