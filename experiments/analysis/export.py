"""Exports of a saved run: Tacview ACMI 2.2 text, KML tracks, and a GIF animation.

Owns the local ENU -> geodetic conversion of the exports (flat earth around the configured origin),
the file formats, and the registry ``EXPORTERS`` of the formats ``dcfsim export --format`` and
``dcfsim run --export`` name (a new format is an ``Exporter`` and one line in it). It reads a saved dataset (timeseries.nc) and its attributes only, and
must never touch the simulation.

The conversion is the small-area (tangent plane) approximation: latitude from the meridian radius
of curvature, longitude from the prime-vertical radius times cos(latitude), both WGS-84 at the
origin. Over the 100 m IMAV field its error is far below a millimetre (it grows with the square of
the distance: about 1e-7 relative at 100 m), well under what Tacview or Google Earth can show.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol
from xml.sax.saxutils import escape

import numpy as np
import xarray as xr

from experiments.analysis.metrics import curve_of
from experiments.runfile import REFERENCE_TIME, saved_config
from fdm.earth import compass_deg, enu_to_geodetic  # noqa: F401 - re-exported: the exports' conversions
from experiments.analysis.outputs import atomic_path, write_text

_COLOURS = ("Red", "Blue", "Green", "Orange", "Violet", "Yellow", "Cyan", "Grey")
_KML_COLOURS = ("ff0000ff", "ffff0000", "ff00aa00", "ff0080ff", "ffff00aa", "ff00ffff", "ffffff00", "ff808080")


def origin_of(ds: xr.Dataset) -> tuple[float, float, float]:
    """(lat_deg, lon_deg, alt_m) of the run's ENU origin, from the config saved with it."""
    o = saved_config(ds.attrs).get("origin") or {}
    return float(o.get("lat_deg", 43.5649)), float(o.get("lon_deg", 1.4816)), float(o.get("alt_m", 150.0))


def _attitude(ds: xr.Dataset):
    """Roll, pitch, yaw in degrees (Tacview: roll positive right wing down, pitch nose up, yaw compass).
    The kinematic model has no pitch (level flight) and its nose points along the heading."""
    roll = np.degrees(ds.bank_rad.values)
    pitch = np.degrees(ds.pitch_rad.values) if "pitch_rad" in ds else np.zeros_like(roll)
    yaw = compass_deg(ds.yaw_rad.values if "yaw_rad" in ds else ds.heading_rad.values)
    return roll, pitch, yaw


def _object_id(k: int) -> str:
    return format(0x101 + k, "x")  # Tacview ids are hexadecimal; 0 is the global object


def acmi_text(ds: xr.Dataset) -> str:
    """The run as a Tacview ACMI 2.2 text file (absolute lon/lat, metres, degrees)."""
    origin = origin_of(ds)
    lat, lon, alt = enu_to_geodetic(ds.east_m.values, ds.north_m.values, ds.up_m.values, origin)
    roll, pitch, yaw = _attitude(ds)
    t = ds.time.values
    a = ds.attrs
    lines = [
        "FileType=text/acmi/tacview",
        "FileVersion=2.2",
        f"0,ReferenceTime={REFERENCE_TIME.strftime('%Y-%m-%dT%H:%M:%SZ')}",
        f"0,Title={a['name']} ({a['model']})",
        "0,DataSource=dcfsim",
        f"0,Comments=seed {a['seed']}; local ENU around {origin[0]:.6f} N {origin[1]:.6f} E {origin[2]:.1f} m,"
        " flat-earth conversion",
    ]
    ids = [_object_id(k) for k in range(ds.sizes["aircraft"])]
    for i, time_s in enumerate(t):
        lines.append(f"#{time_s:.2f}")
        for k, ac in enumerate(ds.aircraft.values):
            if not np.isfinite(lat[i, k]):
                continue
            pose = (f"T={lon[i, k]:.7f}|{lat[i, k]:.7f}|{alt[i, k]:.2f}|"
                    f"{roll[i, k]:.1f}|{pitch[i, k]:.1f}|{yaw[i, k]:.1f}")
            if i == 0:
                pose += (f",Name=wing15,Type=Air+FixedWing,Pilot=aircraft {int(ac)},"
                         f"Color={_COLOURS[k % len(_COLOURS)]}")
            lines.append(f"{ids[k]},{pose}")
        if i == 0:
            lines += _acmi_path(ds, origin)
    return "\n".join(lines) + "\n"


def _path_points(ds, origin, n):
    """The parametric path of a run (with its altitude on a 3-D path; the ground otherwise) as lat, lon, alt."""
    from experiments.analysis.metrics import path_of

    path = path_of(ds)
    f0 = path.evaluate(np.linspace(0.0, 2.0 * np.pi, n))[0]
    up = f0[2] if path.dims == 3 else np.zeros(n)
    return enu_to_geodetic(f0[0], f0[1], up, origin)


def _acmi_path(ds, origin, n: int = 72) -> list[str]:
    """A parametric run's path as static waypoints (Tacview draws them where the path is; implicit runs: none)."""
    if "path_json" not in ds.attrs:
        return []
    lat, lon, alt = _path_points(ds, origin, n + 1)
    return [f"{0x9000 + k:x},T={lon[k]:.7f}|{lat[k]:.7f}|{alt[k]:.2f},Type=Navaid+Static+Waypoint,Name=path {k},"
            "Color=Grey" for k in range(n)]


def _curve_coords(ds, origin, n=73) -> str:
    """The target curve as KML coordinates on the ground (a 3-D parametric path: at its altitude)."""
    if "path_json" in ds.attrs:
        lat, lon, alt = _path_points(ds, origin, n)
        return " ".join(f"{x:.7f},{y:.7f},{z:.2f}" for x, y, z in zip(lon, lat, alt))
    e, nn = curve_of(ds).points(n)
    lat, lon, _ = enu_to_geodetic(e, nn, np.zeros(n), origin)
    return " ".join(f"{x:.7f},{y:.7f},0" for x, y in zip(lon, lat))


def kml_text(ds: xr.Dataset) -> str:
    """One Document: a LineString per aircraft (absolute altitudes) and the target circle on the ground."""
    origin = origin_of(ds)
    lat, lon, alt = enu_to_geodetic(ds.east_m.values, ds.north_m.values, ds.up_m.values, origin)
    a = ds.attrs
    parts = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<kml xmlns="http://www.opengis.net/kml/2.2">',
        "<Document>",
        f"<name>{escape(str(a['name']))} ({escape(str(a['model']))})</name>",
        f"<description>dcfsim run, seed {a['seed']}; {len(ds.time)} samples every {a['log_dt_s']} s"
        "</description>",
    ]
    for k, ac in enumerate(ds.aircraft.values):
        ok = np.isfinite(lat[:, k])
        coords = " ".join(f"{x:.7f},{y:.7f},{z:.2f}" for x, y, z in zip(lon[ok, k], lat[ok, k], alt[ok, k]))
        parts += [
            f'<Style id="ac{int(ac)}"><LineStyle><color>{_KML_COLOURS[k % len(_KML_COLOURS)]}</color>'
            "<width>2</width></LineStyle></Style>",
            f"<Placemark><name>aircraft {int(ac)}</name><styleUrl>#ac{int(ac)}</styleUrl>",
            "<LineString><extrude>0</extrude><tessellate>0</tessellate><altitudeMode>absolute</altitudeMode>",
            f"<coordinates>{coords}</coordinates></LineString></Placemark>",
        ]
    parts += [
        f"<Placemark><name>target {type(curve_of(ds)).__name__.lower()}</name>",
        f"<LineString><altitudeMode>{'absolute' if 'path_json' in ds.attrs else 'clampToGround'}</altitudeMode>"
        f"<coordinates>{_curve_coords(ds, origin)}"
        "</coordinates></LineString></Placemark>",
        "</Document>",
        "</kml>",
    ]
    return "\n".join(parts) + "\n"


class Exporter(Protocol):
    """A file format a saved run can be written in: ``write(ds, path)`` writes the whole file atomically
    (``experiments.analysis.outputs``) from the dataset alone and returns its path; ``suffix`` names the
    default file, RUN_DIR/<run name>.<suffix>."""

    suffix: str

    def write(self, ds: xr.Dataset, path) -> Path: ...


@dataclass(frozen=True)
class TextExporter:
    """An exporter of a text format: the text of the whole file from the dataset."""

    suffix: str
    text: Callable[[xr.Dataset], str]

    def write(self, ds: xr.Dataset, path) -> Path:
        write_text(Path(path), self.text(ds))
        return Path(path)


# `dcfsim export --format NAME` and `dcfsim run --export NAME` name these
EXPORTERS: dict[str, Exporter] = {"acmi": TextExporter("acmi", acmi_text), "kml": TextExporter("kml", kml_text)}


def export_run(ds: xr.Dataset, name: str, run_dir, path=None) -> Path:
    """Write the run in the format `name` (a key of EXPORTERS) to `path`, or to RUN_DIR/<run name>.<suffix>."""
    exporter = EXPORTERS[name]
    return exporter.write(ds, path if path is not None else Path(run_dir) / f"{ds.attrs['name']}.{exporter.suffix}")


def write_gif(ds: xr.Dataset, path, frame_dt_s: float = 2.0, fps: int = 8, dpi: int = 80, trail_s: float = 15.0) -> Path:
    """Top view of the aircraft with short trails, one frame per `frame_dt_s` of flight (75 frames for a
    150 s run, 360 x 360 px at 80 dpi, the title on two lines so that it fits)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter

    t = ds.time.values
    e, n = ds.east_m.values, ds.north_m.values
    step = max(1, int(round(frame_dt_s / float(ds.attrs["log_dt_s"]))))
    frames = list(range(0, t.size, step))
    trail = max(1, int(round(trail_s / float(ds.attrs["log_dt_s"]))))
    a = ds.attrs
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    th = np.linspace(0, 2 * np.pi, 181)
    ax.plot(a["area_center_e_m"] + a["area_radius_m"] * np.cos(th), a["area_center_n_m"] + a["area_radius_m"] * np.sin(th),
            color="tab:red", lw=0.8, ls="--")
    ax.plot(*curve_of(ds).points(181), color="k", lw=0.6)
    lines = [ax.plot([], [], lw=1.0)[0] for _ in range(ds.sizes["aircraft"])]
    dots = [ax.plot([], [], "o", ms=5, color=ln.get_color())[0] for ln in lines]
    lim = a["area_radius_m"] * 1.05
    ax.set_xlim(a["area_center_e_m"] - lim, a["area_center_e_m"] + lim)
    ax.set_ylim(a["area_center_n_m"] - lim, a["area_center_n_m"] + lim)
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    title = ax.set_title("", fontsize=9)
    faults = json.loads(a.get("faults_json", "[]"))

    def draw(i):
        lo = max(0, i - trail)
        for k, (ln, dot) in enumerate(zip(lines, dots)):
            ln.set_data(e[lo:i + 1, k], n[lo:i + 1, k])
            dot.set_data([e[i, k]], [n[i, k]])
        active = [f["kind"] for f in faults if f["start_s"] <= t[i] and (f["end_s"] is None or t[i] < f["end_s"])]
        engaged = "formation on" if t[i] >= a["engage_s"] else "capture"
        title.set_text(f"{a['name']} ({a['model']})\nt = {t[i]:5.1f} s, {engaged}" + (f", {', '.join(active)}"
                                                                                     if active else ""))
        return [*lines, *dots, title]

    fig.tight_layout()
    anim = FuncAnimation(fig, draw, frames=frames, blit=False)
    path = Path(path)
    with atomic_path(path) as tmp:
        # Pillow picks the format from the file name: render to a .gif beside the temporary, then move it
        gif = tmp.with_name(tmp.name + ".gif")
        try:
            anim.save(gif, writer=PillowWriter(fps=fps), dpi=dpi)
            os.replace(gif, tmp)
        finally:
            gif.unlink(missing_ok=True)
            plt.close(fig)
    return path

