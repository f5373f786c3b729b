"""One range per physical quantity, shared by the harness, the plant input and the firmware
parameters (issue #18).

The firmware's own parameter check is the contract: ``odo_params_check`` in
firmware/src/odo_params.c (and the SIL runner's parameter reader,
firmware/ports/sil/odo_sil_params.c, which refuses the same). A value that a scenario, a
replay mapping or a search space may give the firmware is checked against these ranges when
the file is read, so that input the harness calls valid never fails once the run has
started. The true wheel diameter of the plant's wheelsets is the same quantity as the one the
firmware is configured with (the configured one defaults to it), the plant's tick is the
firmware's cycle, and the plant reads the same ranges in its input
(plant/src/input_*.cpp). The speed range is the firmware's bound on any train's speed
(``ODO_CFG_V_MAX_MPS``, firmware/config/odo_config.h): a scenario that starts or aims
faster is refused.

tests/harness/test_contract_ranges.py reads every copy (the firmware's C, the plant's C++,
the schemas of the scenario, the vehicle, the replay mapping and the search space) and fails,
naming the file, the key and both ranges, when one differs from the range here.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Range", "WHEEL_DIAMETER_M", "WHEEL_DIAMETER_TOLERANCE", "CYCLE_MS",
           "PULSES_PER_REV", "FLANK_ERROR", "TIMER_START_US", "SPEED_MPS", "TACHO_COUNT",
           "RANGES"]


@dataclass(frozen=True)
class Range:
    """The closed interval ``[lo, hi]`` of a quantity, in ``unit``."""

    what: str
    lo: float
    hi: float
    unit: str = ""
    owner: str = "the firmware's"   # whose check the range is

    def bounds(self) -> dict:
        """The keywords of a schema field (odosil.schema.Field) holding the quantity in
        ``unit``: ``minimum``, ``maximum`` and whose range it is (a value outside it is
        reported with the range)."""
        return {"minimum": self.lo, "maximum": self.hi,
                "range_of": f"{self.owner} {self.what} range" +
                (f", {self.unit}" if self.unit else "")}

    def text(self) -> str:
        """``[0.3, 1.5] m``: the range as the messages name it."""
        return f"[{self.lo:g}, {self.hi:g}]" + (f" {self.unit}" if self.unit else "")

    def __contains__(self, x: float) -> bool:
        return self.lo <= x <= self.hi   # NaN: outside


# firmware/src/odo_params.c, odo_params_check (the contract)
WHEEL_DIAMETER_M = Range("wheel diameter", 0.3, 1.5, "m")
WHEEL_DIAMETER_TOLERANCE = Range("relative wheel diameter tolerance", 0.0, 0.2)
CYCLE_MS = Range("cycle", 1.0, 100.0, "ms")            # cycle_us 1000 .. 100000
PULSES_PER_REV = Range("tachometer pulses per revolution", 1, 1024)
FLANK_ERROR = Range("flank error bound (a fraction of the edge spacing)", 0.0, 0.5)
TACHO_COUNT = 2                                                   # ODO_TACHO_MAX
# firmware/ports/sil/odo_sil_params.c: the HAL timer's start value (a uint32_t)
TIMER_START_US = Range("HAL timer start", 0, 2**32 - 1, "µs")
# firmware/config/odo_config.h, ODO_CFG_V_MAX_MPS: no train runs faster, either way (the
# speed interval before any measurement); the plant's driver inputs keep to it
SPEED_MPS = Range("speed", -125.0, 125.0, "m/s")

RANGES = {"wheel_diameter_m": WHEEL_DIAMETER_M,
          "wheel_diameter_tolerance": WHEEL_DIAMETER_TOLERANCE,
          "cycle_ms": CYCLE_MS, "pulses_per_rev": PULSES_PER_REV, "flank_error": FLANK_ERROR,
          "timer_start_us": TIMER_START_US, "speed_mps": SPEED_MPS}
