"""The sampled-data loop with the hardware (docs/hardware.md, thesis chapter 5): the plant held
by a zero-order hold at the controller's sample time, the measured outputs through a sensor chain
and a loop delay, the commands through actuators (an ideal saturation, or geared stepper motors
whose torque follows their table at the joint's rate and acceleration), as `quell loop
--actuators ... --json` runs it.

    plant = quell.load_model("plant.json")
    loop = quell.hardware.HardwareLoop(plant, ["d"], ["u"], ["x"], Ts=0.01,
                                       actuators=[quell.hardware.ActuatorSpec("u", limit=0.3)])
    r = loop.run(K, d)             # d: samples x disturbances on t_k = k Ts
    r.actuators[0].feasible, r.peak, r.to_dict()["actuators"]
"""

from __future__ import annotations

from ._quell import (
    ActuatorReport,
    ActuatorSpec,
    HardwareLoop,
    HardwareLoopResult,
    SaturationInterval,
    SensorChain,
    read_actuators,
    read_sensor_chain,
)

__all__ = ["ActuatorReport", "ActuatorSpec", "HardwareLoop", "HardwareLoopResult",
           "SaturationInterval", "SensorChain", "read_actuators", "read_sensor_chain"]

