"""Aircraft report for the JSBSim flying wing: trim, performance, endurance, linear modes.

Owns the figures that characterise the 6-DOF aircraft model and their plots: it builds its
own ``JSBSimWing`` instances (one process, one FDM at a time), trims them, flies the turn
check, integrates the packs, and writes ``aircraft_report.json`` (atomically) and PNGs into
the output folder. It never touches JSBSim property names (those live in
``fdm/jsbsim_wing.py``) and never reads or writes run results of other experiments.

Exposed: ``write_aircraft_report(out_dir, model="wing15", quiet=False) -> dict`` for the
``dcfsim aircraft-report`` CLI, and ``main(argv)`` for ``python -m experiments.apps.aircraft_report``.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from experiments.analysis.outputs import save_figure, write_json
from fdm.battery import Battery, endurance_s, esc_efficiency, pack
from fdm.earth import G0_MPS2
from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR, DEFAULT_MODEL, JSBSimWing, WingInit, WingParams
from fdm.linmodel import modes, stability_derivatives, state_matrix
from experiments.simulation.vehicles.design_cache import envelope_text, trim_envelope
from fdm.trim import (ARM_M, TrimError, TrimPoint, evaluate, max_climb, max_level_speed, min_level_speed,
                      trim_level, trim_turn, wing_init)

TRIM_SPEEDS_MPS = (9.0, 11.0, 13.0, 15.0)
CRUISE_MPS = 11.0
TURN_BANK_DEG = 22.3  # IMAV 2017 circle: 11 m/s on R = 30 m
TRIM_SOC = 0.5  # pack state for the trim figures: mid-flight voltage
SWEEP_MPS = tuple(np.arange(8.0, 18.01, 1.0))

# The mission profile of endurance_mission_min (issue 18): the IMAV 2017 parade as flown, not a cruise.
MISSION = {
    "name": "imav_parade",
    "climb_m": 50.0,  # to the parade height at full throttle (the pack's current limit), best climb speed
    "circle_airspeeds_mps": (11.0, 13.0, 15.0),  # equal time at each: the formation's 11-15 m/s
    "circle_bank_calm_deg": TURN_BANK_DEG,  # R = V^2 / (g tan 22.3 deg): 30 m at 11 m/s, as imav2017
    "wind_mps": 5.0,
    "reserve": 0.20,  # of the energy drawn, kept for the landing
}
_MISSION_BANKS_DEG = (0.0, 10.0, 20.0, 30.0, 40.0, 50.0)


def _engine_file(aircraft_dir: Path, model: str, name: str) -> Path:
    """An engine or propeller file where JSBSim finds it: the aircraft's folder, its Engines/, the engine path."""
    name = name if name.endswith(".xml") else f"{name}.xml"
    where = [aircraft_dir / model, aircraft_dir / model / "Engines", aircraft_dir / "engine"]
    return next((d / name for d in where if (d / name).is_file()), where[-1] / name)


def propeller_tables(aircraft_dir: Path, model: str) -> dict:
    """J, CT, CP and diameter (m) of the model's propeller, read from its JSBSim file."""
    root = ET.parse(aircraft_dir / model / f"{model}.xml").getroot()
    prop_file = root.find("propulsion/engine/thruster").get("file")
    prop = ET.parse(_engine_file(aircraft_dir, model, prop_file)).getroot()
    d = float(prop.findtext("diameter"))
    unit = prop.find("diameter").get("unit", "IN").upper()
    d_m = d * 0.0254 if unit == "IN" else d
    out = {"diameter_m": d_m}
    for name in ("C_THRUST", "C_POWER"):
        rows = prop.find(f"table[@name='{name}']/tableData").text.split()
        arr = np.array(rows, dtype=float).reshape(-1, 2)
        out["J"], out[name] = arr[:, 0], arr[:, 1]
    return out


def motor_constants(aircraft_dir: Path, model: str) -> dict:
    """Kv (rpm/V), Rm (ohm), I0 (A), maxvolts from the model's brushless motor file."""
    root = ET.parse(aircraft_dir / model / f"{model}.xml").getroot()
    eng = ET.parse(_engine_file(aircraft_dir, model, root.find('propulsion/engine').get('file'))).getroot()
    return {k: float(eng.findtext(t)) for k, t in (("kv_rpm_per_v", "velocityconstant"),
            ("rm_ohm", "coilresistance"), ("i0_a", "noloadcurrent"), ("max_volts", "maxvolts"))}


def _new_wing(model: str, pack: str, aircraft_dir: Path, init: WingInit | None = None) -> JSBSimWing:
    return JSBSimWing(WingParams(model=model, pack=pack), init or WingInit(soc=TRIM_SOC), seed=0,
                      aircraft_dir=aircraft_dir)


def _trim_row(tp: TrimPoint) -> dict:
    return {
        "airspeed_mps": tp.airspeed_mps, "alpha_deg": math.degrees(tp.alpha_rad),
        "elevator_deg": math.degrees(tp.elevator_rad), "aileron_deg": math.degrees(tp.aileron_rad),
        "bank_deg": math.degrees(tp.bank_rad), "beta_deg": math.degrees(tp.beta_rad),
        "throttle": tp.throttle, "rpm": tp.rpm, "current_a": tp.battery_current_a,
        "power_w": tp.power_w, "motor_current_a": tp.motor_current_a,
        "motor_power_w": tp.motor_power_w, "shaft_power_w": tp.shaft_power_w,
        "thrust_n": tp.thrust_n, "drag_n": tp.drag_n, "lift_n": tp.lift_n,
        "battery_voltage_v": tp.battery_voltage_v,
        "propeller_efficiency": tp.thrust_n * tp.airspeed_mps / tp.shaft_power_w,
        "motor_efficiency": tp.shaft_power_w / tp.motor_power_w,
    }


def fly_turn(model: str, aircraft_dir: Path, bank_rad: float, airspeed_mps: float = CRUISE_MPS,
             revolutions: float = 1.0) -> dict:
    """Trim a level turn, then fly it in JSBSim with the trimmed controls held; fit the circle."""
    w = _new_wing(model, "3S1P", aircraft_dir)
    tt = trim_turn(w, airspeed_mps, bank_rad)
    init = wing_init(tt, soc=TRIM_SOC)
    psid = tt.turn_rate_radps
    w = _new_wing(model, "3S1P", aircraft_dir, init)
    n = int(round(revolutions * 2 * math.pi / abs(psid) / w.dt_s))
    xy, bank, vh, up = np.empty((n, 2)), np.empty(n), np.empty(n), np.empty(n)
    for k in range(n):
        w.step(1)
        s = w.state()
        xy[k] = s.east_m, s.north_m
        bank[k], vh[k], up[k] = s.roll_rad, s.groundspeed_mps, s.up_m
    # Algebraic least-squares circle: x^2 + y^2 = 2 a x + 2 b y + c.
    a_mat = np.c_[2 * xy, np.ones(n)]
    sol = np.linalg.lstsq(a_mat, (xy ** 2).sum(1), rcond=None)[0]
    radius = float(math.sqrt(sol[2] + sol[0] ** 2 + sol[1] ** 2))
    v_mean, phi_mean = float(vh.mean()), float(bank.mean())
    return {"radius_m": radius, "mean_bank_deg": math.degrees(phi_mean), "mean_speed_mps": v_mean,
            "formula_radius_m": v_mean ** 2 / (G0_MPS2 * math.tan(abs(phi_mean))),
            "trim_radius_m": tt.turn_radius_m, "beta_deg": math.degrees(tt.beta_rad),
            "aileron_deg": math.degrees(tt.aileron_rad), "height_change_m": float(up[-1] - up[0]),
            "alpha_deg": math.degrees(tt.alpha_rad), "pitch_deg": math.degrees(tt.pitch_rad),
            "thrust_n": tt.thrust_n, "lift_n": tt.lift_n,
            "track_e_m": xy[:, 0].tolist(), "track_n_m": xy[:, 1].tolist()}


def static_thrust(model: str, aircraft_dir: Path, seconds: float = 1.0) -> dict:
    """Full throttle, airframe held down, fresh pack: thrust after the rpm has settled.

    The motor and propeller's figure: the ESC's current limit is lifted (on 3S1P it holds the
    pack at the cells' 6.7 A, which leaves about 3.4 N; docs/power.md).
    """
    unlimited = dataclasses.replace(pack("3S1P"), max_current_per_cell_a=1e3)
    w = JSBSimWing(WingParams(model=model, battery=unlimited),
                   WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=1.0, settle_s=0.0), seed=0,
                   aircraft_dir=aircraft_dir)
    w.hold_down(True)
    w.set_controls(0.0, 0.0, 1.0)
    w.step(int(round(seconds / w.dt_s)))
    s = w.state()
    return {"thrust_n": s.thrust_n, "rpm": s.rpm, "motor_current_a": s.motor_current_a,
            "battery_current_a": s.current_a, "battery_voltage_v": s.voltage_v,
            "shaft_power_w": s.shaft_power_w}


def discharge_curve(params, power_w: float, dt_s: float = 10.0) -> tuple[np.ndarray, np.ndarray]:
    b = Battery(params)
    t, v = [0.0], [b.terminal_v(b.current_for_power(power_w))]
    while not b.cut_off:
        b.step(b.current_for_power(power_w), dt_s)
        t.append(t[-1] + dt_s)
        v.append(b.terminal_v())
    return np.array(t), np.array(v)


def circle_banks(airspeed_mps: float, radius_m: float, wind_mps: float, n: int = 720) -> tuple[np.ndarray, np.ndarray]:
    """Bank angle round a ground circle flown at constant airspeed in a steady wind, and the time weights.

    Parametrised by the track angle chi (uniform), with the wind blowing towards chi = 0: the groundspeed
    along the track is w cos chi + sqrt(V^2 - w^2 sin^2 chi), the heading that of the air velocity
    (ground velocity minus wind), the time per step R dchi / Vg, and a coordinated bank
    tan(phi) = V psi_dot / g.
    """
    chi = np.arange(n) * 2 * math.pi / n
    vg = wind_mps * np.cos(chi) + np.sqrt(airspeed_mps ** 2 - (wind_mps * np.sin(chi)) ** 2)
    psi = np.unwrap(np.arctan2(vg * np.sin(chi), vg * np.cos(chi) - wind_mps))
    dchi = 2 * math.pi / n
    dpsi = (np.roll(psi, -1) - np.roll(psi, 1) + 2 * math.pi * (np.arange(n) == 0) + 2 * math.pi * (np.arange(n) == n - 1)) / (2 * dchi)
    psi_dot = dpsi * vg / radius_m
    return np.arctan(airspeed_mps * psi_dot / G0_MPS2), radius_m * dchi / vg


def mission_endurance(wing: JSBSimWing, climb: TrimPoint, mission: dict = MISSION) -> dict:
    """Endurance (min) of a mission profile on this wing and its pack, from full charge.

    The climb at ``climb``'s power (a full-throttle trim) for climb_m / its climb rate; then circles: at
    each airspeed, the power of a trimmed steady turn at the bank the wind asks at each point of the
    circle (``circle_banks``; turn trims every 10 deg of bank, interpolated), time-averaged round the
    circle and over the airspeeds; the pack (``fdm.battery.Battery``) is flown to its cut-off and the
    reserve fraction of the energy drawn is given back at the circling power.
    """
    powers, detail = [], []
    for v in mission["circle_airspeeds_mps"]:
        radius = v ** 2 / (G0_MPS2 * math.tan(math.radians(mission["circle_bank_calm_deg"])))
        bank, dt = circle_banks(v, radius, mission["wind_mps"])
        need = float(np.max(np.abs(bank)))
        grid, pw = [], []
        for b in (b for b in _MISSION_BANKS_DEG if b < math.degrees(need) + 10.0):
            try:
                pw.append(trim_level(wing, v).power_w if b == 0 else trim_turn(wing, v, math.radians(b)).power_w)
            except TrimError:  # no steady turn at this bank: the grid ends below it, at the bank needed if it trims
                if grid and grid[-1] >= math.degrees(need):
                    break
                if b > math.degrees(need):
                    with contextlib.suppress(TrimError):
                        pw.append(trim_turn(wing, v, need).power_w)
                        grid.append(math.degrees(need))
                        break
                return {"endurance_min": None, "not_trimmable": (
                    f"the {v:g} m/s circle needs {math.degrees(need):.1f} deg of bank; {wing.params.model}"
                    f" ({wing.params.pack}) trims"
                    f" no steady turn at {b:g} deg"), "circles": detail}
            grid.append(b)
        p = float(np.sum(np.interp(np.degrees(np.abs(bank)), grid, pw) * dt) / np.sum(dt))
        powers.append(p)
        detail.append({"airspeed_mps": v, "radius_m": radius, "max_bank_deg": math.degrees(need),
                       "min_bank_deg": float(np.degrees(np.min(np.abs(bank)))), "mean_power_w": p})
    p_circle = float(np.mean(powers))
    t_climb = mission["climb_m"] / climb.climb_rate_mps
    b = Battery(wing.battery.params)
    t, dt = 0.0, 1.0
    while not b.cut_off and t < t_climb:
        b.step(b.current_for_power(climb.power_w), dt)
        t += dt
    while not b.cut_off and t < 6 * 3600.0:
        b.step(b.current_for_power(p_circle), dt)
        t += dt
    energy = climb.power_w * t_climb + p_circle * (t - t_climb)
    t_mission = t - mission["reserve"] * energy / p_circle
    return {"endurance_min": t_mission / 60.0, "to_cut_off_min": t / 60.0, "climb_s": t_climb,
            "climb_power_w": climb.power_w, "circle_power_w": p_circle, "circles": detail}


def static_margin(wing: JSBSimWing, trim: TrimPoint, d_alpha_rad: float = math.radians(0.5)) -> float:
    """Static margin (fraction of the MAC) of the flown model: -Cm_alpha / CL_alpha at the trim.

    Measured on the JSBSim wing, not read from the aero file: alpha is stepped either side of the
    trim at the trimmed airspeed, controls held, rates zero; the lift comes from JSBSim's wind-axis
    force and the pitching moment from Iyy qdot (symmetric flight: p = r = 0 and Ixz = 0).
    """
    mass = wing.mass_properties()
    qs = 0.5 * wing.air_density() * trim.airspeed_mps ** 2 * mass["wing_area_m2"]
    out = []
    for a in (trim.alpha_rad + d_alpha_rad, trim.alpha_rad - d_alpha_rad):
        r = evaluate(wing, trim.airspeed_mps, 0.0, 0.0, a, 0.0, trim.elevator, 0.0, trim.throttle, 0.0)
        out.append((wing.aero_drag_lift_n()[1], r[4] / ARM_M * mass["iyy"]))
    cl_alpha = (out[0][0] - out[1][0]) / (2 * d_alpha_rad * qs)
    cm_alpha = (out[0][1] - out[1][1]) / (2 * d_alpha_rad * qs * mass["chord_m"])
    return float(-cm_alpha / cl_alpha)


def _finite(x):
    # Strict JSON has no inf/nan (a zero real part gives an infinite time constant): null.
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite(v) for v in x]
    return x


GUIDANCE_SCENARIO = Path(__file__).resolve().parents[1] / "configs" / "imav2017.yaml"


def guidance_design(model: str, aircraft_dir: Path | None = None) -> dict:
    """What ``guidance.kd: auto`` designs for this airframe on the paper's scenario and autopilot
    (configs/imav2017.yaml; experiments.apps.gain_design, docs/gain_design.md): the gain, the yaw damper the
    rule turns on (0: off), the closed-loop dutch roll it reads. ``error``: why it could not be made."""
    from experiments.apps.gain_design import ONSET_MARGIN, ZETA_ONSET, auto_kd, lateral_design
    from experiments.simulation.config import load_config

    own = aircraft_dir is not None and Path(aircraft_dir).resolve() != DEFAULT_AIRCRAFT_DIR.resolve()
    aircraft = str(Path(aircraft_dir) / model) if own else model
    out = {"scenario": "experiments/configs/imav2017.yaml", "zeta_onset": ZETA_ONSET, "onset_margin": ONSET_MARGIN}
    try:
        cfg = load_config(GUIDANCE_SCENARIO, [f"jsbsim.aircraft={aircraft}"])
        undamped = auto_kd(cfg)
        d, flown = lateral_design(cfg)
    except Exception as err:  # noqa: BLE001 - a design that does not close: the report says why, and goes on
        return {**out, "error": f"{type(err).__name__}: {err}"}
    return {**out, "kd": d.kd, "yaw_damper_fraction": flown.autopilot.yaw_damper_fraction,
            "kd_onset": None if not d.feasible else d.kd_onset, "kd_peak": d.kd_peak, "zeta_peak": d.zeta_peak,
            "zeta_at_kd": d.zeta_at_kd, "kd_max": d.kd_max, "dutch_roll_wn_rps": d.dutch_roll_wn_rps,
            "dutch_roll_zeta": d.dutch_roll_zeta, "zeta_peak_without_damper": undamped.zeta_peak}


def guidance_line(g: dict) -> str:
    """The report's summary line for ``guidance_design``."""
    if "error" in g:
        return f"  guidance.kd auto (imav2017): not designed ({g['error']})"
    why = (f"; without the damper the closed-loop dutch roll's damping peaks at {g['zeta_peak_without_damper']:.3f}"
           f" < {g['zeta_onset']}" if g["yaw_damper_fraction"] > 0.0 else "")
    return (f"  guidance.kd auto (imav2017): kd {g['kd']:.3f} 1/s, yaw damper {g['yaw_damper_fraction']:g}; onset "
            + ("none" if g["kd_onset"] is None else f"{g['kd_onset']:.3f}")
            + f", kd_max {g['kd_max']:.2f}, dutch roll {g['dutch_roll_wn_rps']:.2f} rad/s zeta"
            f" {g['dutch_roll_zeta']:.3f}{why}")


def compute_report(model: str = DEFAULT_MODEL, aircraft_dir: Path | None = None) -> tuple[dict, dict]:
    """All report figures (JSON-ready dict) plus the series the plots need."""
    aircraft_dir = Path(aircraft_dir) if aircraft_dir is not None else DEFAULT_AIRCRAFT_DIR
    prop = propeller_tables(aircraft_dir, model)
    motor = motor_constants(aircraft_dir, model)
    w = _new_wing(model, "3S1P", aircraft_dir)
    mass = w.mass_properties()
    rho = w.air_density()

    trims = {}
    x0 = (0.14, 0.0, 0.9, 0.0, 0.4, 0.0)
    for v in sorted(set(TRIM_SPEEDS_MPS) | set(SWEEP_MPS)):
        tp = trim_level(w, float(v), x0=x0)
        trims[float(v)] = tp
        x0 = (tp.alpha_rad, tp.beta_rad, tp.elevator, tp.aileron, tp.throttle, tp.bank_rad)

    checks = []
    for v in TRIM_SPEEDS_MPS:
        tp = trims[v]
        n = tp.rpm / 60.0
        d = prop["diameter_m"]
        u_axial = v * math.cos(tp.alpha_rad) * math.cos(tp.beta_rad)
        j = u_axial / (n * d)
        cp = float(np.interp(j, prop["J"], prop["C_POWER"]))
        ct = float(np.interp(j, prop["J"], prop["C_THRUST"]))
        checks.append({"airspeed_mps": v, "advance_ratio": j, "shaft_power_w": tp.shaft_power_w,
                       "cp_rho_n3_d5_w": cp * rho * n ** 3 * d ** 5, "thrust_n": tp.thrust_n,
                       "ct_rho_n2_d4_n": ct * rho * n ** 2 * d ** 4})

    # the lift-limit search on its own instance: w's later trims stay those of the elevator-only search
    vmin, vmin_limit = min_level_speed(w, search_wing=_new_wing(model, "3S1P", aircraft_dir))
    vmax = max_level_speed(w)
    climb = max_climb(w, 9.0, 15.0)
    cruise = trim_level(w, CRUISE_MPS)
    a_mat = state_matrix(w, cruise)
    mode_list = modes(a_mat)
    derivatives = stability_derivatives(w, cruise)
    mission_1p = mission_endurance(w, climb)

    w2 = _new_wing(model, "3S2P", aircraft_dir)
    cruise_2p = trim_level(w2, CRUISE_MPS)
    mass_2p = w2.mass_properties()["mass_kg"]
    e1 = endurance_s(w.battery.params, cruise.power_w) / 60.0
    e2 = endurance_s(w2.battery.params, cruise_2p.power_w) / 60.0
    mission_2p = mission_endurance(w2, max_climb(w2, 9.0, 15.0))

    bank = math.radians(TURN_BANK_DEG)
    turn_cw = fly_turn(model, aircraft_dir, bank)
    turn_ccw = fly_turn(model, aircraft_dir, -bank)
    st = static_thrust(model, aircraft_dir)

    p = w.params
    report = {
        "model": model,
        "conventions": {
            "elevator_deg": "trailing edge up positive (both elevons), max +/-%.0f deg" % math.degrees(w.elevon_max_rad),
            "aileron_deg": "positive rolls right (right elevon up)",
            "current_a": "battery current: motor/ESC efficiency + avionics",
            "power_w": "electrical power drawn from the pack",
            "static_margin": "fraction of the mean aerodynamic chord, -Cm_alpha/CL_alpha measured on the JSBSim wing at the 11 m/s trim",
            "stall_limit": "'lift': trimmed CLmax (least level speed over alpha); 'elevator': full-up elevon first",
            "turn_radius_m": "flown in JSBSim, clockwise (right bank, Paparazzi s=+1), 1 revolution, circle fit",
            "derivatives": "per rad, body axes, at the 11 m/s level trim, read back from the flown JSBSim model "
                           "(central differences, fdm.linmodel.stability_derivatives); rates non-dimensional "
                           "(p b/2V, q c/2V, r b/2V); de > 0 trailing edge down, da > 0 rolls right; CLmax and "
                           "alpha_stall_deg with the elevons neutral",
            "endurance_mission_min": "the mission profile 'mission' from full charge to cut-off, less the reserve "
                                     "(fraction of the energy drawn) at the circling power",
            "guidance_design": "guidance.kd: auto on experiments/configs/imav2017.yaml's scenario and autopilot "
                               "(docs/gain_design.md): kd (1/s), the yaw damper the rule turns on (0: off), the "
                               "closed-loop dutch roll's onset gain, peak and the closed roll loop's dutch roll",
        },
        "conditions": {
            "origin_alt_m": p.origin.alt_m, "height_m": 100.0, "air_density_kg_m3": rho,
            "trim_soc": TRIM_SOC, "esc_efficiency": esc_efficiency(cruise.throttle),  # at the cruise duty
            "avionics_power_w": p.avionics_power_w, "dt_s": p.dt_s,
        },
        "mass_properties_3s1p": mass,
        "mass_kg_3s2p": mass_2p,
        "motor": motor,
        "trim": [_trim_row(trims[v]) for v in TRIM_SPEEDS_MPS],
        "shaft_power_check": checks,
        "stall_speed_mps": vmin.airspeed_mps,
        "stall_limit": vmin_limit,
        "stall_alpha_deg": math.degrees(vmin.alpha_rad),
        "stall_elevator_deg": math.degrees(vmin.elevator_rad),
        "stall_cl": vmin.lift_n / (0.5 * rho * vmin.airspeed_mps ** 2 * mass["wing_area_m2"]),
        "static_margin": static_margin(w, cruise),
        "max_level_speed_mps": vmax.airspeed_mps,
        "max_level_power_w": vmax.power_w,
        "max_level_current_a": vmax.battery_current_a,
        "max_climb_rate_mps": climb.climb_rate_mps,
        "best_climb_speed_mps": climb.airspeed_mps,
        "max_climb_current_a": climb.battery_current_a,
        "turn_radius_m": turn_cw["radius_m"],
        "turn_radius_formula_m": CRUISE_MPS ** 2 / (G0_MPS2 * math.tan(bank)),
        "turn_cw": {k: v for k, v in turn_cw.items() if not k.startswith("track")},
        "turn_ccw": {k: v for k, v in turn_ccw.items() if not k.startswith("track")},
        "cruise_power_w_3s1p": cruise.power_w,
        "cruise_power_w_3s2p": cruise_2p.power_w,
        "endurance_min_3s1p": e1,
        "endurance_min_3s2p": e2,
        "endurance_ratio_3s2p_3s1p": e2 / e1,
        "mission": {**MISSION, "circle_airspeeds_mps": list(MISSION["circle_airspeeds_mps"])},
        "endurance_mission_min": {"3S1P": mission_1p["endurance_min"], "3S2P": mission_2p["endurance_min"]},
        # the level-trim range each pack's design step accepts (experiments.simulation.vehicles.design_cache)
        "trimmable_airspeed_mps": {pk: trim_envelope(model, pk, (p.origin.lat_deg, p.origin.lon_deg, p.origin.alt_m),
                                                     None if aircraft_dir == DEFAULT_AIRCRAFT_DIR else aircraft_dir)
                                   for pk in ("3S1P", "3S2P")},
        "mission_3s1p": mission_1p,
        "mission_3s2p": mission_2p,
        "derivatives": derivatives,
        "static_thrust_n": st["thrust_n"],
        "static": st,
        "modes": [{"name": m.name, "real": m.real, "imag": m.imag,
                   "time_constant_s": m.time_constant_s, "damping_ratio": m.damping_ratio}
                  for m in mode_list],
        "state_matrix": {"states": ["u", "v", "w", "p", "q", "r", "phi", "theta"],
                         "A": a_mat.tolist()},
        "guidance_design": guidance_design(model, aircraft_dir),
    }
    series = {"trims": trims, "prop": prop, "turn_cw": turn_cw, "turn_ccw": turn_ccw,
              "cruise": cruise, "cruise_2p": cruise_2p, "bat1": w.battery.params,
              "bat2": w2.battery.params, "modes": mode_list}
    return report, series


def _plots(out_dir: Path, rep: dict, ser: dict) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    trims = ser["trims"]
    v = np.array(sorted(trims))
    tp = [trims[x] for x in v]

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(v, [t.power_w for t in tp], "o-", label="from the pack (ESC, avionics)")
    ax.plot(v, [t.motor_power_w for t in tp], "s-", label="into the motor")
    ax.plot(v, [t.shaft_power_w for t in tp], "^-", label="shaft")
    ax.plot(v, [t.drag_n * t.airspeed_mps for t in tp], "v-", label="drag x airspeed")
    ax.set_xlabel("airspeed (m/s)")
    ax.set_ylabel("power (W)")
    ax.set_title(f"{rep['model']}: level-flight power, 3S1P, {rep['mass_properties_3s1p']['mass_kg']:.2f} kg")
    ax.grid(True, alpha=0.3)
    ax.legend()
    files.append("trim_power.png")
    fig.tight_layout()
    save_figure(fig, out_dir / files[-1], dpi=120)
    plt.close(fig)

    fig, axs = plt.subplots(3, 1, figsize=(6.4, 6.4), sharex=True)
    axs[0].plot(v, [math.degrees(t.alpha_rad) for t in tp], "o-")
    axs[0].set_ylabel("alpha (deg)")
    axs[1].plot(v, [math.degrees(t.elevator_rad) for t in tp], "o-")
    axs[1].set_ylabel("elevator (deg, TE up)")
    axs[2].plot(v, [t.throttle for t in tp], "o-")
    axs[2].set_ylabel("ESC duty")
    axs[2].set_xlabel("airspeed (m/s)")
    for a in axs:
        a.grid(True, alpha=0.3)
    axs[0].set_title("level-flight trim")
    files.append("trim_controls.png")
    fig.tight_layout()
    save_figure(fig, out_dir / files[-1], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for m in ser["modes"]:
        ax.plot([m.real] * (2 if m.imag else 1), [m.imag, -m.imag][: 2 if m.imag else 1], "x", ms=9,
                label=m.name.replace("_", " "))
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("real (1/s)")
    ax.set_ylabel("imag (rad/s)")
    ax.set_title(f"linear modes at {CRUISE_MPS:.0f} m/s")
    ax.grid(True, alpha=0.3)
    ax.legend()
    files.append("modes.png")
    fig.tight_layout()
    save_figure(fig, out_dir / files[-1], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.6, 5.6))
    for key, lab in (("turn_cw", "right bank (clockwise)"), ("turn_ccw", "left bank")):
        t = ser[key]
        ax.plot(t["track_e_m"], t["track_n_m"], label=f"{lab}: R = {t['radius_m']:.2f} m")
    r0 = rep["turn_radius_formula_m"]
    ax.set_aspect("equal")
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_title(f"{CRUISE_MPS:.0f} m/s, {TURN_BANK_DEG} deg bank; V^2/(g tan phi) = {r0:.2f} m")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=8)
    files.append("turn.png")
    fig.tight_layout()
    save_figure(fig, out_dir / files[-1], dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for key, bat, lab in (("cruise", "bat1", "3S1P"), ("cruise_2p", "bat2", "3S2P")):
        t, vv = discharge_curve(ser[bat], ser[key].power_w)
        ax.plot(t / 60, vv, label=f"{lab}, {ser[key].power_w:.1f} W: {t[-1] / 60:.0f} min")
    ax.axhline(ser["bat1"].cutoff_v, color="k", ls="--", lw=0.8, label="cut-off")
    ax.set_xlabel("time (min)")
    ax.set_ylabel("pack voltage under load (V)")
    ax.set_title(f"cruise at {CRUISE_MPS:.0f} m/s")
    ax.grid(True, alpha=0.3)
    ax.legend()
    files.append("endurance.png")
    fig.tight_layout()
    save_figure(fig, out_dir / files[-1], dpi=120)
    plt.close(fig)

    prop = ser["prop"]
    j = np.linspace(0.0, 0.95, 200)
    ct, cp = np.interp(j, prop["J"], prop["C_THRUST"]), np.interp(j, prop["J"], prop["C_POWER"])
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(j, ct, label="CT")
    ax.plot(j, cp, label="CP")
    ax2 = ax.twinx()
    ax2.plot(j, np.where(cp > 0, j * ct / np.maximum(cp, 1e-9), np.nan), "g--", label="efficiency")
    ax2.set_ylabel("efficiency J CT / CP")
    for c in rep["shaft_power_check"]:
        ax.axvline(c["advance_ratio"], color="grey", lw=0.6)
    ax.set_xlabel("advance ratio J (grey: trim points)")
    ax.set_title("APC 8x6E (UIUC)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left")
    ax2.legend(loc="upper right")
    files.append("propeller.png")
    fig.tight_layout()
    save_figure(fig, out_dir / files[-1], dpi=120)
    plt.close(fig)
    return files


def write_aircraft_report(out_dir: Path, model: str = DEFAULT_MODEL, quiet: bool = False,
                          aircraft_dir: Path | None = None) -> dict:
    """Compute the report, write ``aircraft_report.json`` (atomically) and the PNGs; return it."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    report, series = compute_report(model, aircraft_dir)
    report["plots"] = _plots(out_dir, report, series)
    write_json(out_dir / "aircraft_report.json", _finite(report))
    if not quiet:
        print(summary(report))
    return report


def summary(r: dict) -> str:
    lines = [f"aircraft report: {r['model']}  mass {r['mass_properties_3s1p']['mass_kg']:.3f} kg (3S1P), "
             f"{r['mass_kg_3s2p']:.3f} kg (3S2P)"]
    for t in r["trim"]:
        lines.append(f"  trim {t['airspeed_mps']:4.1f} m/s: alpha {t['alpha_deg']:5.2f} deg, elevator "
                     f"{t['elevator_deg']:5.2f} deg, duty {t['throttle']:.3f}, {t['rpm']:5.0f} rpm, "
                     f"{t['current_a']:.2f} A, {t['power_w']:.1f} W")
    lines.append(f"  static margin {r['static_margin']:.3f} MAC")
    lines.append(f"  stall {r['stall_speed_mps']:.2f} m/s ({r['stall_limit']}-limited, alpha {r['stall_alpha_deg']:.1f} deg, "
                 f"elevator {r['stall_elevator_deg']:.1f} deg, CL {r['stall_cl']:.3f}), max level "
                 f"{r['max_level_speed_mps']:.2f} m/s, max climb {r['max_climb_rate_mps']:.2f} m/s")
    for pk, env in r.get("trimmable_airspeed_mps", {}).items():
        lines.append(f"  trimmable level airspeed {envelope_text(env, r['model'], pk)}: configs outside it are refused")
    lines.append(f"  turn radius {r['turn_radius_m']:.2f} m (cw), {r['turn_ccw']['radius_m']:.2f} m (ccw), "
                 f"formula {r['turn_radius_formula_m']:.2f} m")
    lines.append(f"  endurance {r['endurance_min_3s1p']:.1f} min (3S1P), {r['endurance_min_3s2p']:.1f} min (3S2P); "
                 f"static thrust {r['static_thrust_n']:.2f} N")
    em = r["endurance_mission_min"]
    if em["3S1P"] is None or em["3S2P"] is None:
        why = r["mission_3s1p"].get("not_trimmable") or r["mission_3s2p"].get("not_trimmable")
        lines.append(f"  mission {r['mission']['name']}: not trimmable ({why})")
    else:
        lines.append(f"  mission {r['mission']['name']}: {em['3S1P']:.1f} min (3S1P), {em['3S2P']:.1f} min (3S2P); "
                     f"circling {r['mission_3s1p']['circle_power_w']:.1f} W, climb {r['mission_3s1p']['climb_s']:.0f} s")
    lines.append("  derivatives at 11 m/s (per rad): " + ", ".join(
        f"{k} {v:.4g}" for k, v in r["derivatives"].items() if k not in ("airspeed_mps", "alpha_deg")))
    for m in r["modes"]:
        lines.append(f"  mode {m['name']:12s} {m['real']:8.3f} {m['imag']:+8.3f}j 1/s")
    if "guidance_design" in r:
        lines.append(guidance_line(r["guidance_design"]))
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="output folder")
    ap.add_argument("--model", default=DEFAULT_MODEL, help="JSBSim model name under aircraft/")
    ap.add_argument("--aircraft-dir", type=Path, default=None, help="override the aircraft folder")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    write_aircraft_report(args.out, args.model, args.quiet, args.aircraft_dir)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
