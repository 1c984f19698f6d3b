"""Paparazzi telemetry exports (the ground segment's tab-separated CSV) -> an xarray Dataset in SI and local ENU.

The file: one header row of ``MESSAGE:field`` columns (plus ``Time``, ``UTC``, ``GPS_lat(deg)``,
``GPS_long(deg)``), tab-separated, one row per 0.25 s, empty cells where a message was not received in that
row. Paparazzi's units: GPS speed in cm/s, angles in rad (ATTITUDE psi is the NED yaw, clockwise from north),
NAVIGATION positions in m in the flight plan's local frame (x east, y north), GVF omega a clockwise-positive
course-rate command in rad/s (Paparazzi's convention, s = +1 clockwise).

What comes out (``read_log``): one ``time`` dimension (s, the log's own clock) with

- ``east_m``, ``north_m``: the GPS fix projected about the flight plan's origin (the origin is found by
  matching the projected fixes to NAVIGATION pos_x/pos_y where that message is fresh; NAVIGATION positions
  are decimetre-rounded and arrive at about 1 Hz, the GPS at 4 Hz);
- ``gps_fresh``: 1 where the fix changed from the row before (a new fix), 0 where the row repeats it;
- ``groundspeed_mps`` (GPS:speed / 100), ``course_rad`` (ENU, counter-clockwise from east, from the fixes:
  central differences of the fresh fixes, interpolated to every row), ``vel_e_mps``, ``vel_n_mps``;
- ``heading_rad`` (ENU, from ATTITUDE psi), ``bank_rad`` (ATTITUDE phi, right wing down positive),
  ``pitch_rad``;
- ``gvf_*``: the GVF message as logged (ke, s, omega, omega_d, t_norm, n_norm, error, phi);
- ``block`` (flight-plan block number) and ``segment`` (0, 1, ... one per run of rows in the same block).

``split_blocks(ds)`` gives one Dataset per segment. Anything that is not such an export raises
``FlightLogError`` whose str() is the one line shown.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import xarray as xr

EARTH_RADIUS_M = 6378137.0  # WGS-84 equatorial; an equirectangular projection over a 1 km field errs < 1 cm

# column -> (variable, scale to SI, units, long name)
COLUMNS = {
    "GVF:ke": ("gvf_ke", 1.0, "1", "GVF gain ke as logged (Paparazzi's, on its normalised ellipse function)"),
    "GVF:s": ("gvf_s", 1.0, "1", "GVF direction s as logged (+1 clockwise)"),
    "GVF:omega": ("gvf_omega_radps", 1.0, "rad s-1", "GVF course-rate command as logged (ENU, counter-clockwise positive)"),
    "GVF:omega_d": ("gvf_omega_d_radps", 1.0, "rad s-1", "GVF feed-forward course rate as logged (ENU, counter-clockwise positive)"),
    "GVF:t_norm": ("gvf_t_norm", 1.0, "1", "norm of the field's tangential term as logged"),
    "GVF:n_norm": ("gvf_n_norm", 1.0, "1", "norm of the field's normal term as logged"),
    "GVF:error": ("gvf_error", 1.0, "1", "GVF error as logged (phi, or phi plus the IK-GVF's reference)"),
    "GVF:phi": ("gvf_phi", 1.0, "1", "value of the path's implicit function at the aircraft as logged"),
    "GPS:speed": ("groundspeed_mps", 0.01, "m s-1", "GPS ground speed"),
    "ATTITUDE:phi": ("bank_rad", 1.0, "rad", "bank angle, positive right wing down"),
    "ATTITUDE:theta": ("pitch_rad", 1.0, "rad", "pitch angle"),
    "NAVIGATION:pos_x": ("nav_east_m", 1.0, "m", "NAVIGATION pos_x: east of the flight plan's origin"),
    "NAVIGATION:pos_y": ("nav_north_m", 1.0, "m", "NAVIGATION pos_y: north of the flight plan's origin"),
    "NAVIGATION:cur_block": ("block", 1.0, "1", "flight-plan block number"),
}
REQUIRED = ("Time", "GPS_lat(deg)", "GPS_long(deg)", "ATTITUDE:psi", *COLUMNS)
MIN_ROWS = 20


class FlightLogError(ValueError):
    """A file that is not a Paparazzi telemetry export of a GVF flight; str() is the one line shown."""


def _number(text: str, line: int, col: str, path) -> float:
    if text == "" or text.strip() == "":
        return math.nan
    try:
        v = float(text)
    except ValueError:
        raise FlightLogError(f"{path}: line {line}, column {col}: not a number ({text[:20]!r})") from None
    if not math.isfinite(v):
        raise FlightLogError(f"{path}: line {line}, column {col}: not a finite number ({text[:20]!r})")
    return v


def read_table(path) -> dict[str, np.ndarray]:
    """The export's numeric columns (the UTC column is skipped) as float arrays, NaN for empty cells."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as err:
        raise FlightLogError(f"{path}: cannot read ({err.strerror or err})") from None
    if b"\0" in raw[:4096]:
        raise FlightLogError(f"{path}: a binary file, not a Paparazzi telemetry export (tab-separated text)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise FlightLogError(f"{path}: not UTF-8 text, not a Paparazzi telemetry export") from None
    lines = text.splitlines()
    if not lines or "\t" not in lines[0]:
        raise FlightLogError(f"{path}: not a Paparazzi telemetry export (no tab-separated header row)")
    header = lines[0].split("\t")
    if header[0] != "Time" or not any(":" in h for h in header):
        raise FlightLogError(f"{path}: not a Paparazzi telemetry export (header must start with Time and"
                             " hold MESSAGE:field columns)")
    missing = [c for c in REQUIRED if c not in header]
    if missing:
        raise FlightLogError(f"{path}: missing column {missing[0]}"
                             + (f" (and {len(missing) - 1} more)" if len(missing) > 1 else ""))
    if len(set(header)) != len(header):
        dup = next(h for h in header if header.count(h) > 1)
        raise FlightLogError(f"{path}: column {dup} appears twice")
    index = {c: header.index(c) for c in REQUIRED}
    cols = {c: [] for c in REQUIRED}
    for n, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        cells = line.split("\t")
        if len(cells) != len(header):
            raise FlightLogError(f"{path}: line {n}: {len(cells)} cells, the header has {len(header)}")
        for c, i in index.items():
            cols[c].append(_number(cells[i], n, c, path))
    out = {c: np.asarray(v, dtype=float) for c, v in cols.items()}
    t = out["Time"]
    if len(t) < MIN_ROWS:
        raise FlightLogError(f"{path}: {len(t)} rows, fewer than the {MIN_ROWS} a flight needs")
    if np.isnan(t).any():
        raise FlightLogError(f"{path}: line {int(np.argmax(np.isnan(t))) + 2}, column Time: empty")
    bad = np.flatnonzero(np.diff(t) <= 0.0)
    if bad.size:
        raise FlightLogError(f"{path}: line {bad[0] + 3}, column Time: not after the row before")
    lat, lon = out["GPS_lat(deg)"], out["GPS_long(deg)"]
    ok = np.isfinite(lat) & np.isfinite(lon)
    if ok.sum() < MIN_ROWS:
        raise FlightLogError(f"{path}: fewer than {MIN_ROWS} rows with a GPS fix")
    if np.any(np.abs(lat[ok]) > 90.0) or np.any(np.abs(lon[ok]) > 180.0):
        raise FlightLogError(f"{path}: column GPS_lat(deg)/GPS_long(deg): outside [-90, 90] x [-180, 180] degrees")
    return out


def _ffill(v: np.ndarray) -> np.ndarray:
    """Empty cells take the last value received (the message was not resent in that row)."""
    v = v.copy()
    good = np.isfinite(v)
    if not good.any():
        return v
    idx = np.where(good, np.arange(len(v)), 0)
    np.maximum.accumulate(idx, out=idx)
    v = v[idx]
    first = np.argmax(good)
    v[:first] = np.nan
    return v


def project(lat_deg, lon_deg, lat0_deg: float, lon0_deg: float):
    """Equirectangular east, north (m) of (lat, lon) about (lat0, lon0)."""
    east = np.radians(np.asarray(lon_deg) - lon0_deg) * EARTH_RADIUS_M * math.cos(math.radians(lat0_deg))
    north = np.radians(np.asarray(lat_deg) - lat0_deg) * EARTH_RADIUS_M
    return east, north


def _course(t, east, north, fresh):
    """Course (ENU) and ground-velocity direction from the fresh fixes by central differences."""
    tf, ef, nf = t[fresh], east[fresh], north[fresh]
    ve = np.gradient(ef, tf)
    vn = np.gradient(nf, tf)
    ang = np.unwrap(np.arctan2(vn, ve))
    return np.interp(t, tf, ang)


def read_log(path) -> xr.Dataset:
    """A Paparazzi telemetry export as a Dataset in SI and the flight plan's local ENU frame."""
    path = Path(path)
    tab = read_table(path)
    t = tab["Time"]
    lat, lon = _ffill(tab["GPS_lat(deg)"]), _ffill(tab["GPS_long(deg)"])
    first = int(np.argmax(np.isfinite(lat)))
    lat[:first], lon[:first] = lat[first], lon[first]
    lat0, lon0 = float(lat[first]), float(lon[first])
    east, north = project(lat, lon, lat0, lon0)
    fresh = np.r_[True, (np.diff(lat) != 0.0) | (np.diff(lon) != 0.0)]
    if fresh.sum() < MIN_ROWS:
        raise FlightLogError(f"{path}: the GPS fix changes in fewer than {MIN_ROWS} rows (no flight)")
    data = {name: _ffill(tab[col] * scale) for col, (name, scale, _, _) in COLUMNS.items()}
    block = data["block"]
    if np.isnan(block).all():
        raise FlightLogError(f"{path}: column NAVIGATION:cur_block: empty in every row")
    block[np.isnan(block)] = block[np.isfinite(block)][0]
    if np.any(block != np.round(block)) or np.any(block < 0):
        raise FlightLogError(f"{path}: column NAVIGATION:cur_block: not a block number (a whole number >= 0)")
    # the flight plan's origin: NAVIGATION pos where it is fresh (it arrives at about 1 Hz, lagging the fix
    # by up to a row), matched to the projected fix of the same row
    ne, nn = data["nav_east_m"], data["nav_north_m"]
    nav_fresh = np.r_[False, (np.diff(ne) != 0.0) | (np.diff(nn) != 0.0)] & np.isfinite(ne) & np.isfinite(nn)
    if nav_fresh.sum() >= 5:
        off_e = float(np.median(ne[nav_fresh] - east[nav_fresh]))
        off_n = float(np.median(nn[nav_fresh] - north[nav_fresh]))
        frame = "flight plan (NAVIGATION pos_x/pos_y)"
    else:
        off_e = off_n = 0.0
        frame = "first GPS fix (NAVIGATION positions missing)"
    east, north = east + off_e, north + off_n
    origin_lat = lat0 - math.degrees(off_n / EARTH_RADIUS_M)
    origin_lon = lon0 - math.degrees(off_e / (EARTH_RADIUS_M * math.cos(math.radians(lat0))))
    course = _course(t, east, north, fresh)
    gs = data["groundspeed_mps"]
    gs_f = np.where(np.isfinite(gs), gs, 0.0)
    psi = _ffill(tab["ATTITUDE:psi"])
    seg = np.r_[0, np.cumsum(np.diff(block) != 0)].astype(np.int32)
    t_attrs = {"units": "s", "long_name": "time since the log's start (the export's Time)"}
    coords = {"time": ("time", t, t_attrs),
              "block": ("time", block.astype(np.int32), {"long_name": "flight-plan block number"}),
              "segment": ("time", seg, {"long_name": "run of consecutive rows in one block, from 0"})}
    dv = {
        "east_m": (east, "m", "east of the flight plan's origin (GPS fix, local ENU)"),
        "north_m": (north, "m", "north of the flight plan's origin (GPS fix, local ENU)"),
        "gps_fresh": (fresh.astype(np.int8), "1", "1 where the GPS fix is new in this row"),
        "course_rad": (np.angle(np.exp(1j * course)), "rad", "course from the fixes, ENU, counter-clockwise from east"),
        "vel_e_mps": (gs_f * np.cos(course), "m s-1", "ground velocity east (GPS speed along the course)"),
        "vel_n_mps": (gs_f * np.sin(course), "m s-1", "ground velocity north (GPS speed along the course)"),
        "heading_rad": (np.angle(np.exp(1j * (math.pi / 2 - psi))), "rad", "heading (ATTITUDE psi), ENU"),
    }
    for col, (name, _scale, units, long) in COLUMNS.items():
        if name != "block":
            dv[name] = (data[name], units, long)
    variables = {k: ("time", v, {"units": u, "long_name": ln}) for k, (v, u, ln) in dv.items()}
    ds = xr.Dataset(variables, coords=coords)
    ds.attrs.update({
        "source_file": path.name, "frame": f"local ENU, origin: {frame}",
        "origin_lat_deg": origin_lat, "origin_lon_deg": origin_lon,
        "format": "Paparazzi telemetry export (tab-separated MESSAGE:field columns)",
    })
    return ds


def segments(ds: xr.Dataset) -> list[dict]:
    """One row per segment: its index, block, start and end time and duration (s)."""
    out = []
    seg = ds["segment"].values
    t = ds["time"].values
    for k in np.unique(seg):
        idx = np.flatnonzero(seg == k)
        dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
        out.append({"segment": int(k), "block": int(ds["block"].values[idx[0]]), "start_s": float(t[idx[0]]),
                    "end_s": float(t[idx[-1]]), "duration_s": float(t[idx[-1]] - t[idx[0]] + dt),
                    "rows": int(idx.size)})
    return out


def split_blocks(ds: xr.Dataset) -> list[xr.Dataset]:
    """The log as one Dataset per segment (consecutive rows in one flight-plan block)."""
    return [ds.isel(time=ds["segment"].values == s["segment"]) for s in segments(ds)]
