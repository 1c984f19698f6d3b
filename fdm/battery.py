"""Battery pack of the 1.5 m wing (3S1P or 3S2P Panasonic NCR18650B) and its ESC, in Python.

The pack that flies is inside the JSBSim model (``aircraft/wing15/Systems/power.xml``); this
module is its Python reference: the same equations, used for endurance at a constant power,
for the pack parameters the adapter writes into the model, and by the test that flies the
XML pack against it. Owns the pack's electrical state (state of charge, the voltage of one
RC pair, charge and energy drawn, a latching cut-off for endurance figures) and the ESC's
efficiency table. It never touches JSBSim, property names or imperial units: SI only.

Model (per cell, scaled by the series/parallel count): open-circuit voltage versus SOC from
a table, series resistance R0, one RC pair (R1, C1) for the slow polarisation, Coulomb
counting. The RC pair is integrated exactly for a current held constant over the step, so
the step size does not change the answer. Sources of the numbers: aircraft/README.md.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

# NCR18650B open-circuit voltage per cell versus state of charge (estimate, NCA-typical,
# aircraft/SOURCES.md); the 0.0 -> 2.50 V point is the datasheet's
# discharge end voltage, added so the table spans the whole SOC range.
NCR18650B_SOC = (0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
NCR18650B_OCV_V = (2.50, 3.00, 3.17, 3.30, 3.44, 3.53, 3.61, 3.69, 3.79, 3.88, 3.97, 4.07, 4.18)


# ESC efficiency versus applied duty (estimate for the KISS 18A; shape after Gong and
# Verstraete, AIAA 2017-4955: switching losses weigh most at low duty, none at full duty).
# The same table is in aircraft/wing15/Systems/power.xml (electrical/esc/efficiency).
ESC_DUTY = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
ESC_EFFICIENCY = (0.60, 0.70, 0.80, 0.86, 0.89, 0.91, 0.925, 0.935, 0.945, 0.955, 0.97)


def esc_efficiency(duty: float) -> float:
    """ESC efficiency (output / input power) at an applied duty 0..1."""
    return _interp(duty, ESC_DUTY, ESC_EFFICIENCY)


def esc_input_power_w(motor_power_w: float, duty: float, brake: bool = False) -> float:
    """Power the ESC draws from the pack for ``motor_power_w`` into the motor (< 0 braking).

    Driving: motor power / efficiency. Braking: efficiency x the regenerated power when the
    ESC brakes (``brake``), none otherwise (a freewheeling ESC does not reverse the current).
    """
    eta = esc_efficiency(duty)
    if motor_power_w >= 0.0:
        return motor_power_w / eta
    return motor_power_w * eta if brake else 0.0


@dataclass(frozen=True)
class BatteryParams:
    """Pack parameters. Per-cell values; the pack is ``series`` x ``parallel`` cells."""

    series: int = 3
    parallel: int = 1
    # 3.2 Ah is the datasheet minimum (3.35 typical): the packs of a fleet are not new cells
    # and the cruise discharge (about 1C on 1P) delivers less than the C/5 rating.
    capacity_ah: float = 3.2
    r0_ohm: float = 0.040
    r1_ohm: float = 0.015
    c1_f: float = 300.0
    cell_mass_kg: float = 0.0475
    # Cut-off on the loaded terminal voltage (ESC low-voltage cut-off, 3.0 V a cell); it must
    # stay below threshold for cutoff_delay_s so a short full-throttle sag does not trip it.
    cutoff_v_per_cell: float = 3.0
    cutoff_delay_s: float = 1.0
    # Cell current rating (datasheet maximum continuous discharge, 2C): the ESC's soft limit
    # holds the pack current at max_current_per_cell_a x parallel (and at most the ESC's 18 A).
    max_current_per_cell_a: float = 6.7
    soc_table: tuple[float, ...] = NCR18650B_SOC
    ocv_table_v: tuple[float, ...] = NCR18650B_OCV_V

    @property
    def r0_pack_ohm(self) -> float:
        return self.r0_ohm * self.series / self.parallel

    @property
    def r1_pack_ohm(self) -> float:
        return self.r1_ohm * self.series / self.parallel

    @property
    def c1_pack_f(self) -> float:
        return self.c1_f * self.parallel / self.series

    @property
    def capacity_pack_c(self) -> float:
        return self.capacity_ah * self.parallel * 3600.0

    @property
    def cutoff_v(self) -> float:
        return self.cutoff_v_per_cell * self.series

    @property
    def cells_mass_kg(self) -> float:
        return self.cell_mass_kg * self.series * self.parallel


def pack(name: str, **overrides) -> BatteryParams:
    """Battery parameters for a named pack, ``"3S1P"`` or ``"3S2P"``."""
    table = {"3S1P": 1, "3S2P": 2}
    if name not in table:
        raise ValueError(f"unknown pack {name!r}; expected one of {sorted(table)}")
    return BatteryParams(series=3, parallel=table[name], **overrides)


def _interp(x: float, xs: tuple[float, ...], ys: tuple[float, ...]) -> float:
    # Scalar linear interpolation, clamped; np.interp costs ~5 us a call on scalars and
    # this runs once per FDM step.
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    i = bisect.bisect_right(xs, x)
    x0, x1 = xs[i - 1], xs[i]
    return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - x0) / (x1 - x0)


@dataclass
class Battery:
    """Mutable pack state; ``step`` advances it by one time step at a given current."""

    params: BatteryParams = field(default_factory=BatteryParams)
    soc: float = 1.0
    v_rc_v: float = 0.0
    charge_drawn_c: float = 0.0
    energy_drawn_j: float = 0.0
    current_a: float = 0.0
    cut_off: bool = False
    _below_s: float = 0.0

    def __post_init__(self) -> None:
        # Pack constants, cached: step() runs once per FDM step.
        p = self.params
        self._r0 = p.r0_pack_ohm
        self._r1 = p.r1_pack_ohm
        self._tau = p.r1_pack_ohm * p.c1_pack_f
        self._cap_c = p.capacity_pack_c
        self._cutoff_v = p.cutoff_v
        self._decay_dt = None
        self._decay = 0.0
        self._refresh()

    def _refresh(self) -> None:
        p = self.params
        self._ocv = p.series * _interp(self.soc, p.soc_table, p.ocv_table_v)
        self.v_term = self._ocv - self.current_a * self._r0 - self.v_rc_v

    def prime(self, current_a: float) -> None:
        """Set the pack as if it had carried ``current_a`` long enough for the RC pair to settle."""
        self.current_a = max(0.0, current_a)
        self.v_rc_v = self.current_a * self._r1
        self._refresh()

    def ocv_v(self) -> float:
        """Open-circuit pack voltage at the present SOC."""
        return self._ocv

    def terminal_v(self, current_a: float | None = None) -> float:
        """Loaded pack voltage for ``current_a`` (default: the last step's current, cached)."""
        if current_a is None:
            return self.v_term
        return self._ocv - current_a * self._r0 - self.v_rc_v

    def step(self, current_a: float, dt_s: float) -> float:
        """Draw ``current_a`` (A, >= 0 discharging) for ``dt_s``; returns the terminal voltage."""
        if current_a < 0.0:
            current_a = 0.0  # no regeneration: the ESC does not charge the pack
        v_term = self._ocv - current_a * self._r0 - self.v_rc_v
        self.current_a = current_a
        self.charge_drawn_c += current_a * dt_s
        self.energy_drawn_j += current_a * v_term * dt_s
        self.soc = max(0.0, self.soc - current_a * dt_s / self._cap_c)
        # Exact solution of C1 dv/dt = I - v/R1 over the step, current constant.
        if dt_s != self._decay_dt:
            self._decay_dt, self._decay = dt_s, math.exp(-dt_s / self._tau)
        a = self._decay
        self.v_rc_v = self.v_rc_v * a + current_a * self._r1 * (1.0 - a)
        if v_term < self._cutoff_v or self.soc <= 0.0:
            self._below_s += dt_s
            if self._below_s >= self.params.cutoff_delay_s or self.soc <= 0.0:
                self.cut_off = True
        else:
            self._below_s = 0.0
        self._refresh()
        return self.v_term

    def step_power(self, power_w: float, dt_s: float) -> float:
        """Deliver ``power_w`` at the terminals for ``dt_s`` (< 0 charges); returns the voltage.

        The current solves P = I (E - I R0) with E = OCV - v_RC (the root that is continuous
        through P = 0; past the pack's maximum power it is clamped there), held over the step:
        the equations of the JSBSim pack (power.xml). No cut-off here: the ESC limits softly.
        """
        e = self._ocv - self.v_rc_v
        disc = max(0.0, e * e - 4.0 * self._r0 * power_w)
        i = 2.0 * power_w / (e + math.sqrt(disc))
        v_term = e - i * self._r0
        self.current_a = i
        self.charge_drawn_c += i * dt_s
        self.energy_drawn_j += i * v_term * dt_s
        self.soc = min(1.0, max(0.0, self.soc - i * dt_s / self._cap_c))
        self.v_rc_v += (i * self._r1 - self.v_rc_v) * (1.0 - math.exp(-dt_s / self._tau))
        self._refresh()
        return v_term

    def current_for_power(self, power_w: float) -> float:
        """Current that delivers ``power_w`` at the terminals now (P = I (E - I R0))."""
        e = self._ocv - self.v_rc_v
        r = self._r0
        disc = e * e - 4.0 * r * power_w
        if disc < 0.0:
            raise ValueError(f"pack cannot deliver {power_w:.1f} W (max {e * e / (4 * r):.1f} W)")
        return (e - math.sqrt(disc)) / (2.0 * r)


def endurance_s(params: BatteryParams, power_w: float, dt_s: float = 1.0,
                t_max_s: float = 6 * 3600.0) -> float:
    """Time from full charge to cut-off at a constant terminal power ``power_w``.

    Constant power is what a trimmed cruise draws: the motor's electrical power at a given
    thrust and rpm does not depend on the supply voltage (the ESC duty adapts), so as the
    pack sags the current rises.
    """
    b = Battery(params)
    n = 0
    while not b.cut_off:
        b.step(b.current_for_power(power_w), dt_s)
        n += 1
        if n * dt_s > t_max_s:
            break
    return n * dt_s
