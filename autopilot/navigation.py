"""What an aircraft knows of where it is: the navigation estimate the guidance flies on.

Owns ``Navigator``: with ``gps`` navigation, the last GPS fix dead-reckoned to now, its velocity turning
at the turn the aircraft commands (a coordinated turn at its airspeed setpoint); with ``truth``, an
ideal INS (position and ground velocity as flown). Before the first fix is published the aircraft
flies on its power-up position (the true one), as an autopilot's INS does before GPS lock.
"""

from __future__ import annotations

import numpy as np

from autopilot.sensors import Gps, coordinated_turn_rate


class Navigator:
    def __init__(self, gps: Gps | None, airspeed_sp_mps: np.ndarray) -> None:
        """gps: the fleet's receivers (None: truth navigation); airspeed_sp_mps: per aircraft, for the
        turn the commanded bank gives."""
        self.gps = gps
        self.airspeed_sp_mps = airspeed_sp_mps

    def estimate(self, now_s: float, bank_cmd_rad: np.ndarray, st):
        """(east_m, north_m, vel_e_mps, vel_n_mps) arrays: the guidance's view of each aircraft now.

        st: the true FleetState, read only as the INS's truth (navigation truth) and before the first fix."""
        if self.gps is None:
            return st.east_m, st.north_m, st.vel_e_mps, st.vel_n_mps
        turn = coordinated_turn_rate(bank_cmd_rad, self.airspeed_sp_mps)  # the turn it commands propagates the fix
        e, n, ve, vn = self.gps.dead_reckoned(now_s, turn)
        if not np.all(np.isfinite(e)):  # no fix yet: fly on the power-up position until the first fix
            ok = np.isfinite(e)
            e, n = np.where(ok, e, st.east_m), np.where(ok, n, st.north_m)
            ve, vn = np.where(ok, ve, st.vel_e_mps), np.where(ok, vn, st.vel_n_mps)
        return e, n, ve, vn
