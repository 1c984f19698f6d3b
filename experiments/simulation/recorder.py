"""The run's log: the variables every model and the run's own model log, their buffers, and the Dataset.

Owns the preallocated time x aircraft buffers (the common variables of ``experiments.runfile`` and the
vehicle model's ``log_vars``), the per-edge phase errors, one row per logged tick, and the labelled
dataset built from the rows written (a run that stopped early keeps the rows it has).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
import xarray as xr

from experiments.runfile import AIRCRAFT_VARS, EDGE_ERROR, EDGE_ERROR_ALIASES


class RowObserver(Protocol):
    """Something that watches the log as it is written (a live stream): ``open(meta)`` before the first row
    (the run's dataset attributes, with ``aircraft_ids`` and ``edges`` by id), ``frame(t_s, rows,
    edge_error_rad)`` after each row (rows[name]: the row of every time x aircraft variable, read-only
    views), ``close()`` at the end, however the run ends. It must never change what it is given.

    An observer that reads the log itself has ``attach_log(logs, edge_log, table)``, told the log arrays
    once they exist, and is then told of each row by ``logged(i, t_s)`` (row i of every log is whole)
    instead of ``frame()``. If one has ``rows_together`` true, the logs are column blocks of one
    (rows, every variable's aircraft then the edges) table, in the order of ``logs`` (a row is then
    one block of memory, copied whole); table is that array, or None when the logs are separate."""

    def open(self, meta: dict) -> None: ...

    def frame(self, t_s: float, rows: dict[str, np.ndarray], edge_error_rad: np.ndarray) -> None: ...

    def close(self) -> None: ...


class Recorder:
    def __init__(self, n_log: int, n_aircraft: int, n_edges: int, vehicle_vars: dict[str, tuple[str, str]], curve,
                 edge_errors, reference_radius_m: float, step_s: float = 0.0, observers=()) -> None:
        """curve: the run's nominal curve (its phase is logged); edge_errors: phases -> wrap(B^T theta - z*);
        observers: RowObserver's told of each row (tick * step_s its time)."""
        self.vars = {**AIRCRAFT_VARS, **vehicle_vars}
        self.observers = list(observers)
        self.step_s = step_s
        self.logs, self.edge_log, self.table = self._allocate(n_log, n_aircraft, n_edges)
        self._by_index = [o for o in self.observers if hasattr(o, "attach_log")]
        self._by_row = [o for o in self.observers if not hasattr(o, "attach_log")]
        for obs in self._by_index:
            obs.attach_log(self.logs, self.edge_log, self.table)
        self.curve = curve
        self.edge_errors = edge_errors
        self.r_ref = reference_radius_m
        self.rows = 0  # rows written whole: a row counts once this moved past it

    def _allocate(self, n_log: int, n_aircraft: int, n_edges: int):
        """The logs, NaN-filled: one array each, or column blocks of one row table (rows_together)."""
        names = list(self.vars)
        if not any(getattr(obs, "rows_together", False) for obs in self.observers):
            return ({name: np.full((n_log, n_aircraft), np.nan) for name in names},
                    np.full((n_log, n_edges), np.nan), None)
        table = np.full((n_log, n_aircraft * len(names) + n_edges), np.nan)
        logs = {name: table[:, k * n_aircraft:(k + 1) * n_aircraft] for k, name in enumerate(names)}
        return logs, table[:, len(names) * n_aircraft:], table

    def record(self, st, bank_cmd_rad, formation, tick: int, extras: dict[str, np.ndarray]) -> None:
        """One row: the true state, the commands, the formation's view, and the model's own variables."""
        theta = self.curve.phase_rad(st.east_m, st.north_m)
        i, row = self.rows, self.logs
        row["east_m"][i] = st.east_m
        row["north_m"][i] = st.north_m
        row["up_m"][i] = st.up_m
        row["course_rad"][i] = st.course_rad
        row["heading_rad"][i] = st.heading_rad
        row["groundspeed_mps"][i] = st.groundspeed_mps
        row["airspeed_mps"][i] = st.airspeed_mps
        row["bank_rad"][i] = st.bank_rad
        row["bank_cmd_rad"][i] = bank_cmd_rad
        row["radius_cmd_m"][i] = self.r_ref + formation.u_r
        row["phase_rad"][i] = theta
        row["table_size"][i] = formation.table_sizes(tick)
        row["away"][i] = formation.away
        for name, arr in extras.items():
            row[name][i] = arr
        self.edge_log[i] = self.edge_errors(theta)
        self.rows += 1
        if self.observers:
            t_s = float(np.round(tick * self.step_s, 9))  # as the dataset's time coordinate
            for obs in self._by_index:
                obs.logged(i, t_s)
            if self._by_row:
                rows = {name: log[i] for name, log in self.logs.items()}
                for obs in self._by_row:
                    obs.frame(t_s, rows, self.edge_log[i])

    def dataset(self, time_s: np.ndarray, coords: dict, attrs: dict) -> xr.Dataset:
        """The rows written as one labelled dataset (time x aircraft, time x edge)."""
        n = self.rows
        data_vars = {
            name: (("time", "aircraft"), self.logs[name][:n], {"units": units, "long_name": long})
            for name, (units, long) in self.vars.items()
        }
        data_vars["edge_error_rad"] = (("time", "edge"), self.edge_log[:n],
                                       {"units": EDGE_ERROR[0], "long_name": EDGE_ERROR[1], **EDGE_ERROR_ALIASES})
        return xr.Dataset(data_vars, coords={"time": ("time", time_s, {"units": "s"}), **coords}, attrs=attrs)
