"""The named records a flight model hands to the rest of the simulator (SI units, local ENU).

``FleetState`` is the same from every vehicle model (one array entry per aircraft); ``WingSense`` and
``WingLog`` are what one JSBSim wing reports at each control tick and at each logged row.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np


@dataclass(frozen=True)
class FleetState:
    """Sensed kinematic state of a fleet, one array entry per aircraft (SI, ENU).

    The same fields come out of every vehicle model, so guidance and formation never know which
    model runs. The arrays may be views of the model's buffers: valid until its next step.
    """

    east_m: np.ndarray
    north_m: np.ndarray
    up_m: np.ndarray
    vel_e_mps: np.ndarray  # ground velocity
    vel_n_mps: np.ndarray
    airspeed_mps: np.ndarray
    heading_e: np.ndarray  # unit heading vector (cos psi, sin psi)
    heading_n: np.ndarray
    bank_rad: np.ndarray

    @property
    def heading_rad(self) -> np.ndarray:
        return np.arctan2(self.heading_n, self.heading_e)

    @property
    def course_rad(self) -> np.ndarray:
        return np.arctan2(self.vel_n_mps, self.vel_e_mps)

    @property
    def groundspeed_mps(self) -> np.ndarray:
        return np.sqrt(self.vel_e_mps * self.vel_e_mps + self.vel_n_mps * self.vel_n_mps)


class WingSense(NamedTuple):
    """What the autopilot loop reads of a wing at each control tick (SI, ENU; the true values, to
    which the vehicle adds its sensors' errors)."""

    east_m: float
    north_m: float
    up_m: float
    vel_e_mps: float
    vel_n_mps: float
    airspeed_mps: float
    roll_rad: float
    pitch_rad: float
    yaw_rad: float  # nose direction, ENU, counter-clockwise from east
    p_radps: float
    q_radps: float
    r_radps: float
    vel_u_mps: float  # climb rate


class WingLog(NamedTuple):
    """What a run logs of a wing besides its WingSense (SI), and the ground-strike latch."""

    pitch_rad: float
    yaw_rad: float
    alpha_rad: float
    elevon_left_rad: float
    elevon_right_rad: float
    throttle: float
    rpm: float
    current_a: float
    voltage_v: float
    soc: float
    energy_used_j: float
    esc_limit: float
    ground_strike: bool
