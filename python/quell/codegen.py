"""Controller code for the microcontroller (docs/codegen.md): a float32-friendly realization,
the portable C99 of one step as text and the float32 error bound, as `quell codegen --target
c99` computes them, without files.

    code, bound = quell.codegen.c99(K, Ts=1e-3, prefix="lqg")
    code.header, code.source, code.multiply_adds, bound.bound
"""

from __future__ import annotations

import math

import numpy as _np

from ._quell import (
    ControllerRealization,
    Float32ErrorBound,
    GeneratedCode,
    emit_c99,
    float32_error_bound,
    realize_controller,
)

__all__ = ["ControllerRealization", "Float32ErrorBound", "GeneratedCode", "c99", "emit_c99",
           "float32_error_bound", "realize_controller"]

HORIZON = 1.0  # s of the float32 bound by default, as `quell codegen --horizon`


def c99(K, Ts: float = 0.0, prefix: str = "quell_controller", realization: str = "modal",
        method: str = "tustin", prewarp_frequency: float = 0.0, saturation=None,
        description: str = "", horizon: float = HORIZON):
    """The C99 code of the controller K and its float32 error bound: K realized in `realization`
    ('modal' | 'balanced'; a continuous K discretized at Ts [s] by `method`), emitted with
    `prefix` (a C identifier) and `saturation` (one limit a command, a single value for all, or
    None), the bound over `horizon` seconds (at least one sample). Returns (GeneratedCode,
    Float32ErrorBound). Raises InvalidArgument as realize_controller and emit_c99."""
    r = realize_controller(K, Ts, realization, method, prewarp_frequency)
    if saturation is not None:
        limits = [float(s) for s in (saturation if hasattr(saturation, "__len__") else [saturation])]
        saturation = _np.array(limits * K.noutputs if len(limits) == 1 else limits)
    code = emit_c99(r, prefix, saturation, description)
    samples = max(1, int(math.floor(horizon / code.Ts + 0.5)))
    return code, float32_error_bound(r, samples)
