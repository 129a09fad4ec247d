"""Controller code for the microcontroller (docs/codegen.md): a float32-friendly realization,
the portable C99 of one step as text and the float32 error bound, as `quell codegen --target
c99` computes them, without files; and the Q15 / Q31 code and its scaling, as `quell codegen
--fixed-point`.

    code, bound = quell.codegen.c99(K, Ts=1e-3, prefix="lqg")
    code.header, code.source, code.multiply_adds, bound.bound
    code, scaling = quell.codegen.fixed_point(K, Ts=1e-3, format="q15", headroom=2)
    scaling.state_exponent, scaling.bound
"""

from __future__ import annotations

import math

import numpy as _np

from ._quell import (
    ControllerRealization,
    FixedPointScaling,
    Float32ErrorBound,
    GeneratedCode,
    emit_c99,
    emit_fixed_point_c99,
    fixed_point_scaling,
    float32_error_bound,
    realize_controller,
)

__all__ = ["ControllerRealization", "FixedPointScaling", "Float32ErrorBound", "GeneratedCode",
           "c99", "emit_c99", "emit_fixed_point_c99", "fixed_point", "fixed_point_scaling",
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
    code = emit_c99(r, prefix, _limits(saturation, K.noutputs), description)
    samples = max(1, int(math.floor(horizon / code.Ts + 0.5)))
    return code, float32_error_bound(r, samples)


def fixed_point(K, Ts: float = 0.0, format: str = "q15", headroom: float = 1.0,
                input_range=None, prefix: str = "quell_controller", realization: str = "modal",
                method: str = "tustin", prewarp_frequency: float = 0.0, saturation=None,
                description: str = ""):
    """The integer C99 of the controller K, as `quell codegen --fixed-point FORMAT --headroom H
    --input-range R`: K realized as in c99, scaled in `format` ('q15' | 'q31') for |y_l| <=
    input_range (one value a measurement, a single value for all, or None: 1 each), its bounds
    times `headroom` >= 1. Returns (GeneratedCode, FixedPointScaling); the scaling's bound is
    the CLI's fixed_point error_bound. Raises InvalidArgument as fixed_point_scaling and
    emit_fixed_point_c99."""
    r = realize_controller(K, Ts, realization, method, prewarp_frequency)
    if input_range is not None:
        input_range = _np.atleast_1d(_np.asarray(input_range, dtype=float))
    s = fixed_point_scaling(r, format, headroom, input_range)
    return emit_fixed_point_c99(r, s, prefix, _limits(saturation, K.noutputs), description), s


def _limits(saturation, commands: int):
    """One saturation limit per command from a list or a single value (None stays None), as
    the CLI's --saturation."""
    if saturation is None:
        return None
    limits = [float(s) for s in (saturation if hasattr(saturation, "__len__") else [saturation])]
    return _np.array(limits * commands if len(limits) == 1 else limits)
