"""The power chain against exact results and against a second implementation.

Python reference (fdm/battery.py): charge is the integral of the current, the RC pair follows
its analytic step response, the constant-power root delivers the power. JSBSim pack
(aircraft/wing15/Systems/power.xml): it drains when the motor runs with the jsbsim package
alone, it agrees with the Python reference over a cruise-climb-glide profile, its circuit is
the one JSBSim's motor draws, the ESC limits the current and the voltage softly without
latching, and the propeller freewheels at zero throttle (braking, and regenerating, only
when asked)."""

import json
import math
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from fdm.battery import (ESC_DUTY, ESC_EFFICIENCY, NCR18650B_OCV_V, NCR18650B_SOC, Battery, BatteryParams,
                         endurance_s, esc_efficiency, esc_input_power_w, pack)
from fdm.jsbsim_wing import JSBSimWing, WingInit, WingParams
from fdm.trim import trim_level, wing_init

AIRCRAFT = Path(__file__).resolve().parents[1] / "aircraft"
POWER_XML = AIRCRAFT / "wing15" / "Systems" / "power.xml"


# Panasonic NCR18650B datasheet: 3.2 Ah minimum capacity a cell (3.35 Ah typical); the packs are
# cells in series x cells in parallel, and only the parallel cells add capacity.
DATASHEET_CELL_AH = 3.2
CELLS_IN_PARALLEL = {"3S1P": 1, "3S2P": 2}


def test_pack_capacity_is_the_datasheet_figure():
    root = ET.parse(POWER_XML).getroot()
    defaults = {p.text.strip(): float(p.get("value")) for p in root.iter("property") if p.get("value") is not None}
    assert defaults["electrical/battery/capacity-c"] == DATASHEET_CELL_AH * 3600.0 * 1  # the XML's 3S1P default
    assert defaults["electrical/battery/series"] == 3
    for name, parallel in CELLS_IN_PARALLEL.items():
        assert pack(name).capacity_pack_c == pytest.approx(DATASHEET_CELL_AH * 3600.0 * parallel, rel=1e-12)


@pytest.mark.parametrize("pack_name", sorted(CELLS_IN_PARALLEL))
def test_jsbsim_soc_falls_by_the_charge_drawn_over_the_datasheet_capacity(pack_name):
    # Held down at 60 % throttle for 2 s: the SOC the JSBSim pack reports falls by the charge it drew
    # (the integral of its own current, summed here frame by frame) over 3.2 Ah x the parallel cells.
    w = JSBSimWing(WingParams(pack=pack_name), WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=0.8,
                                                        settle_s=0.0), seed=0)
    w.hold_down(True)
    w.set_throttle(0.6)
    q = 0.0
    for _ in range(int(2.0 / w.dt_s)):
        w.step(1)
        q += w.state().current_a * w.dt_s
    s = w.state()
    assert q > 2.0 * 2.0  # several amps for 2 s: a drain well above the rounding
    assert s.charge_drawn_c == pytest.approx(q, rel=1e-9)
    capacity_c = DATASHEET_CELL_AH * 3600.0 * CELLS_IN_PARALLEL[pack_name]
    assert 0.8 - s.soc == pytest.approx(q / capacity_c, rel=1e-9)


# ------------------------------------------------------------------ Python reference
def test_charge_is_integral_of_current():
    b = Battery(pack("3S1P"))
    dt = 0.01
    t = np.arange(0.0, 600.0, dt)
    i = 2.0 + 1.5 * np.sin(2 * np.pi * t / 37.0) ** 2  # 2-3.5 A, held over each step
    for ik in i:
        b.step(float(ik), dt)
    q = float(np.sum(i) * dt)
    assert b.charge_drawn_c == pytest.approx(q, rel=1e-12)
    assert 1.0 - b.soc == pytest.approx(q / (3.2 * 3600.0), rel=1e-12)


def test_rc_pair_step_response_is_exact():
    p = pack("3S1P")
    b = Battery(p)
    i, dt, n = 3.0, 0.37, 40  # a coarse step: the exact update must not care
    for _ in range(n):
        b.step(i, dt)
    tau = p.r1_pack_ohm * p.c1_pack_f
    assert b.v_rc_v == pytest.approx(i * p.r1_pack_ohm * (1 - math.exp(-n * dt / tau)), rel=1e-12)
    assert b.terminal_v(i) == pytest.approx(b.ocv_v() - i * p.r0_pack_ohm - b.v_rc_v, rel=1e-12)


def test_current_for_power_delivers_the_power():
    b = Battery(pack("3S2P"), soc=0.4)
    i = b.current_for_power(35.0)
    assert i * b.terminal_v(i) == pytest.approx(35.0, rel=1e-12)


@pytest.mark.parametrize("power_w", [35.0, -12.0])
def test_step_power_delivers_the_power_both_ways(power_w):
    b = Battery(pack("3S1P"), soc=0.6)
    b.prime(2.0)
    e = b.ocv_v() - b.v_rc_v
    v = b.step_power(power_w, 0.01)
    assert b.current_a * v == pytest.approx(power_w, rel=1e-12)
    assert v == pytest.approx(e - b.current_a * b.params.r0_pack_ohm, rel=1e-12)
    assert (b.current_a < 0.0) == (power_w < 0.0)  # negative power charges


def test_esc_power_rules():
    assert esc_input_power_w(20.0, 0.5) == pytest.approx(20.0 / 0.91, rel=1e-12)
    assert esc_input_power_w(-5.0, 0.2) == 0.0  # freewheeling ESC: nothing back
    assert esc_input_power_w(-5.0, 0.2, brake=True) == pytest.approx(-5.0 * 0.80, rel=1e-12)
    assert esc_efficiency(1.0) > esc_efficiency(0.5) > esc_efficiency(0.1)


def test_cutoff_latches_and_needs_persistence():
    # The Python model's latching cut-off defines the endurance figure (time to 3.0 V a cell).
    p = BatteryParams(cutoff_delay_s=1.0)
    b = Battery(p, soc=0.03)
    for _ in range(50):  # 30 A sags below 9 V; a 0.5 s spike must not trip the cut-off ...
        b.step(30.0, 0.01)
    assert not b.cut_off
    b.step(0.5, 0.01)
    for _ in range(101):  # ... a sustained one must, and it stays tripped.
        b.step(30.0, 0.01)
    assert b.cut_off
    b.step(0.0, 0.01)
    assert b.cut_off


def test_endurance_matches_energy_integral():
    # At constant power P the time to cut-off is the usable energy / P; the usable energy is
    # the integral of the terminal voltage over the charge drawn, computed here independently.
    p = pack("3S1P")
    power = 30.0
    t = endurance_s(p, power, dt_s=1.0)
    b = Battery(p)
    e = 0.0
    while not b.cut_off:
        i = b.current_for_power(power)
        e += i * b.terminal_v(i) * 0.5
        b.step(i, 0.5)
    assert t == pytest.approx(e / power, rel=2e-3)
    assert b.energy_drawn_j == pytest.approx(e, rel=1e-9)


def test_xml_tables_are_the_python_ones():
    root = ET.parse(POWER_XML).getroot()
    tables = {}
    for f in root.iter("fcs_function"):
        t = f.find("function//table/tableData")
        if t is not None:
            tables[f.get("name")] = np.array(t.text.split(), float).reshape(-1, 2)
    esc = tables["electrical/esc/efficiency"]
    ocv = tables["electrical/battery/emf-v"]  # E = series x OCV(SOC) - v_RC
    assert esc[:, 0].tolist() == list(ESC_DUTY) and esc[:, 1].tolist() == list(ESC_EFFICIENCY)
    assert ocv[:, 0].tolist() == list(NCR18650B_SOC) and ocv[:, 1].tolist() == list(NCR18650B_OCV_V)


# ------------------------------------------------------------------ the JSBSim pack alone
_STANDALONE = textwrap.dedent("""
    import json, sys
    import jsbsim
    fdm = jsbsim.FGFDMExec(sys.argv[1], None)
    fdm.set_debug_level(0)
    fdm.set_aircraft_path(".")
    fdm.set_engine_path("engine")
    assert fdm.load_model("wing15")
    fdm["ic/terrain-elevation-ft"] = 0.0
    fdm["ic/h-sl-ft"] = 1000.0
    fdm["ic/u-fps"] = 36.0
    fdm.run_ic()
    out = {"loaded": sorted(m for m in ("fdm", "autopilot", "formation", "experiments") if m in sys.modules)}
    def run(throttle, n):
        fdm["fcs/throttle-cmd-norm"] = throttle
        q = e = 0.0
        for _ in range(n):
            fdm.run()
            q += fdm["electrical/battery/current-a"] * fdm["simulation/dt"]
            e += fdm["electrical/battery/current-a"] * fdm["electrical/battery/voltage-v"] * fdm["simulation/dt"]
        return q, e
    names = ("soc", "energy-used-j", "charge-used-c", "voltage-v", "current-a")
    read = lambda: {k: fdm["electrical/battery/" + k] for k in names}
    out["start"] = read()
    out["motor_on"] = run(0.6, 600)
    out["after_motor"] = read()
    out["rpm"] = fdm["propulsion/engine/propeller-rpm"]
    out["motor_off"] = run(0.0, 600)
    out["after_off"] = read()
    out["capacity_c"] = fdm["electrical/battery/capacity-c"]
    print(json.dumps(out))
""")


def test_jsbsim_model_alone_drains_its_battery_when_the_motor_runs(tmp_path):
    script = tmp_path / "standalone.py"
    script.write_text(_STANDALONE)
    res = subprocess.run([sys.executable, "-I", str(script), str(AIRCRAFT)], capture_output=True, text=True,
                         cwd=tmp_path, timeout=120)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert out["loaded"] == []  # the jsbsim package alone
    s0, s1, s2 = out["start"], out["after_motor"], out["after_off"]
    q_on, e_on = out["motor_on"]
    assert s0["soc"] == 1.0 and s0["energy-used-j"] == 0.0
    assert out["rpm"] > 3000.0 and q_on / 5.0 > 2.0  # the motor ran and drew several amps
    # What the pack integrated is the current and power it reports, step by step.
    assert s1["charge-used-c"] == pytest.approx(q_on, rel=1e-9)
    assert s1["energy-used-j"] == pytest.approx(e_on, rel=1e-9)
    # The state of charge against the datasheet, not against a capacity read back from the same model:
    # Panasonic NCR18650B, 3.2 Ah a cell (the minimum rating), the default pack 3S1P, one cell in parallel.
    assert out["capacity_c"] == pytest.approx(DATASHEET_CELL_AH * 3600.0 * 1, rel=1e-12)
    assert s0["soc"] - s1["soc"] == pytest.approx(q_on / (DATASHEET_CELL_AH * 3600.0 * 1), rel=1e-9)
    # Motor off: only the avionics (3 W) drain it.
    q_off, e_off = out["motor_off"]
    assert e_off / 5.0 == pytest.approx(3.0, rel=1e-6)
    assert s2["soc"] < s1["soc"]


# ------------------------------------------------------------------ the JSBSim pack in flight
@pytest.fixture(scope="module")
def cruise():
    return trim_level(JSBSimWing(WingParams(), WingInit(soc=0.5), seed=0), 11.0)


def _profile_controls(tp, t):
    """Cruise 20 s, full-throttle climb 15 s, glide 25 s (throttle 0, nose 4 deg lower)."""
    if t < 20.0:
        return tp.throttle, tp.pitch_rad
    if t < 35.0:
        return 1.0, tp.pitch_rad + math.radians(4.0)
    return 0.0, tp.pitch_rad - math.radians(4.0)


def _fly_profile(params, tp, soc0, ref: Battery | None = None):
    """Fly the profile with a wing leveller and a pitch hold; the Python reference, if given,
    is stepped on the motor's own power and the applied duty after every JSBSim frame."""
    w = JSBSimWing(params, wing_init(tp, soc=soc0), seed=0)
    dt = w.dt_s
    log = []
    for k in range(int(60.0 / dt)):
        t = k * dt
        if k % 2 == 0:
            s = w.state()
            thr, pitch_sp = _profile_controls(tp, t)
            elev = tp.elevator - 1.0 * (s.pitch_rad - pitch_sp) - 0.3 * s.q_radps
            ail = tp.aileron - 0.8 * (s.roll_rad - tp.bank_rad) - 0.2 * s.p_radps
            w.set_controls(elev, ail, thr)
        w.step(1)
        s = w.state()
        if ref is not None:
            p = esc_input_power_w(s.motor_voltage_v * s.motor_current_a, s.duty, params.esc_brake)
            v = ref.step_power(p + params.avionics_power_w, dt)
        log.append((t, s, None if ref is None else (ref.soc, v, ref.charge_drawn_c, ref.energy_drawn_j)))
    return log


@pytest.mark.slow
def test_xml_pack_flies_like_the_python_reference(cruise):
    # A small pack (0.2 Ah cells) so the 60 s profile sweeps SOC 0.9 -> ~0.65 through the OCV
    # table's bends; the climb hits the 1P current limit and the glide freewheels.
    bp = BatteryParams(capacity_ah=0.2)
    params = WingParams(battery=bp)
    ref = Battery(bp, soc=0.9)
    ref.prime(cruise.battery_current_a)
    log = _fly_profile(params, cruise, 0.9, ref)
    soc_err = max(abs(s.soc - r[0]) for _, s, r in log)
    v_err = max(abs(s.voltage_v / r[1] - 1.0) for _, s, r in log)
    s_end, r_end = log[-1][1], log[-1][2]
    assert soc_err < 0.005  # the acceptance: 0.5 % of SOC ...
    assert v_err < 0.01  # ... and 1 % of voltage
    # Same equations, two implementations: they agree to rounding, not just to the acceptance.
    assert soc_err < 1e-9 and v_err < 1e-9
    assert s_end.charge_drawn_c == pytest.approx(r_end[2], rel=1e-9)
    assert s_end.energy_drawn_j == pytest.approx(r_end[3], rel=1e-9)
    assert 0.3 < s_end.soc < 0.7  # the profile did sweep the table
    climb = [s for t, s, _ in log if 25.0 < t < 35.0]
    glide = [s for t, s, _ in log if t > 45.0]
    assert min(s.esc_limit for s in climb) < 0.9  # the limit engaged ...
    assert max(s.current_a for s in climb) < 6.7 * 1.05  # ... and held the 1P rating
    assert all(abs(s.motor_current_a) < 1e-6 and s.rpm > 1000.0 for s in glide)  # freewheeling


def test_motor_draws_the_current_the_circuit_predicts():
    # The XML solves the circuit before JSBSim's motor runs: JSBSim's motor current must be
    # (V_m - b) / Rm at the voltage and back-EMF the XML used, and the pack current the ESC's
    # input for that motor power plus the avionics.
    w = JSBSimWing(WingParams(), WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=0.6, settle_s=0.0), seed=0)
    w.hold_down(True)
    worst = 0.0
    for thr in (0.2, 0.6, 1.0, 0.0, 0.4):
        w.set_throttle(thr)
        for _ in range(120):
            w.step(1)
            s = w.state()
            back_emf = w._fdm.get_property_value("electrical/motor/back-emf-v")
            worst = max(worst, abs((s.motor_voltage_v - back_emf) / 0.16 - s.motor_current_a))
            i_esc = esc_input_power_w(s.motor_voltage_v * s.motor_current_a, s.duty) / s.voltage_v
            assert s.current_a == pytest.approx(i_esc + 3.0 / s.voltage_v, rel=1e-9, abs=1e-9)
    assert worst < 1e-9


def test_pack_voltage_reaches_the_motor():
    # Same duty, held down, fresh versus nearly empty pack: the motor sees duty x pack voltage,
    # so the static rpm follows Kv (duty V - I R) of the brushless model (Kv 1100, R 0.16).
    rpm = {}
    for soc in (1.0, 0.15):
        w = JSBSimWing(WingParams(battery=BatteryParams(max_current_per_cell_a=30.0)),
                       WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=soc, settle_s=0.0), seed=0)
        w.hold_down(True)
        w.set_controls(0.0, 0.0, 0.6)
        w.step(240)
        s = w.state()
        assert s.esc_limit == 1.0
        assert s.motor_voltage_v == pytest.approx(0.6 * s.voltage_v, rel=1e-12)
        assert s.rpm == pytest.approx(1100.0 * (s.motor_voltage_v - s.motor_current_a * 0.16), rel=0.01)
        rpm[soc] = s.rpm
    assert rpm[0.15] < 0.9 * rpm[1.0]


@pytest.mark.parametrize("pack_name, limit_a", [("3S1P", 6.7), ("3S2P", 13.4)])
def test_current_limit_holds_the_cells_rating(pack_name, limit_a):
    # Full throttle, static: the motor alone would draw 15-20 A; the ESC brings the pack
    # current down to the cells' rating and holds it there (integral loop: steady error 0).
    w = JSBSimWing(WingParams(pack=pack_name), WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=0.9,
                                                        settle_s=0.0), seed=0)
    w.hold_down(True)
    w.set_throttle(1.0)
    w.step(int(3.0 / w.dt_s))
    s = w.state()
    assert s.esc_limit < 0.95
    assert s.current_a == pytest.approx(limit_a, rel=0.002)
    assert s.thrust_n > 2.0


def test_low_voltage_limit_is_soft_and_recovers():
    # A nearly empty pack at full throttle: the loaded voltage is held near 3.0 V a cell by a
    # reduced duty, the motor keeps running (no latch), and the duty comes back once the load drops.
    w = JSBSimWing(WingParams(), WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=0.06, settle_s=0.0),
                   seed=0)
    w.hold_down(True)
    w.set_throttle(1.0)
    w.step(int(3.0 / w.dt_s))
    s = w.state()
    assert s.esc_limit < 0.9 and s.voltage_v == pytest.approx(9.0, rel=0.01)
    assert s.rpm > 3000.0 and s.thrust_n > 0.5 and not s.battery_empty
    w.set_throttle(0.25)
    w.step(int(2.0 / w.dt_s))
    s = w.state()
    assert s.esc_limit == 1.0 and s.voltage_v > 9.0 and s.duty == pytest.approx(0.25, rel=1e-12)


def test_settling_and_trim_do_not_drain(cruise):
    w = JSBSimWing(WingParams(), WingInit(throttle=1.0, soc=0.7, settle_s=2.0), seed=0)
    s = w.state()
    assert s.soc == 0.7 and s.energy_drawn_j == 0.0 and s.charge_drawn_c == 0.0 and s.esc_limit == 1.0
    trim_level(w, 13.0)
    s = w.state()
    assert s.soc == 0.7 and s.energy_drawn_j == 0.0


# ------------------------------------------------------------------ zero throttle
def _glide(brake: bool, tp, seconds: float = 8.0):
    w = JSBSimWing(WingParams(esc_brake=brake), wing_init(tp, soc=0.8), seed=0)
    w.set_throttle(0.0)
    out = []
    for _ in range(int(seconds / w.dt_s / 2)):
        s = w.state()
        w.set_controls(tp.elevator - 1.0 * (s.pitch_rad - tp.pitch_rad + 0.07) - 0.3 * s.q_radps,
                       tp.aileron - 0.8 * (s.roll_rad - tp.bank_rad) - 0.2 * s.p_radps, 0.0)
        w.step(2)
        out.append(w.state())
    return w, out


def test_zero_throttle_freewheels_with_windmill_drag(cruise):
    w, out = _glide(False, cruise)
    s = out[-1]
    # Windmilling: spinning, no motor current, the pack carries the avionics only, never charged.
    assert s.rpm > 1500.0 and abs(s.motor_current_a) < 1e-9
    assert min(x.current_a for x in out) > 0.0
    assert s.current_a * s.voltage_v == pytest.approx(3.0, rel=1e-9)
    # The drag is the propeller table's negative side at the advance ratio flown (APC 8x6E,
    # UIUC to J 0.95, its last slope beyond): CT(J) rho n^2 D^4, read from the XML.
    root = ET.parse(AIRCRAFT / "engine" / "APC_8x6E.xml").getroot()
    tab = {t.get("name"): np.array(t.find("tableData").text.split(), float).reshape(-1, 2) for t in root.iter("table")}
    d = 8 * 0.0254
    n = s.rpm / 60.0
    j = s.airspeed_mps * math.cos(s.alpha_rad) * math.cos(s.beta_rad) / (n * d)
    ct = float(np.interp(j, tab["C_THRUST"][:, 0], tab["C_THRUST"][:, 1]))
    cp = float(np.interp(j, tab["C_POWER"][:, 0], tab["C_POWER"][:, 1]))
    assert ct < 0.0 and cp < 0.0  # past zero thrust and zero torque: the air drives the propeller
    assert s.thrust_n == pytest.approx(ct * w.air_density() * n**2 * d**4, rel=0.05)
    assert -0.5 < s.thrust_n < -0.02
    # Steady windmilling: the air's torque on the propeller balances the motor's friction I0 / Kv.
    q_friction = 0.4 / (1100 * 2 * math.pi / 60)
    assert -cp * w.air_density() * n**2 * d**5 / (2 * math.pi) == pytest.approx(q_friction, rel=0.1)


def test_braking_esc_stops_the_propeller(cruise):
    # Duty 0 on a braking ESC shorts the windings: the propeller stops, its energy heats the
    # coils, nothing goes back to the pack (the avionics still draw).
    w, out = _glide(True, cruise)
    assert out[-1].rpm < 100.0
    assert out[-1].current_a * out[-1].voltage_v == pytest.approx(3.0, rel=1e-9)
    assert out[-1].thrust_n > -0.02  # a stopped propeller has no windmill drag in this model


@pytest.mark.parametrize("brake", [False, True])
def test_only_a_braking_esc_regenerates(cruise, brake):
    # Throttle cut from full to 0.2, held down: above the new duty's speed the braking ESC
    # drives the current back (the pack charges), the freewheeling one lets the propeller coast.
    w = JSBSimWing(WingParams(esc_brake=brake, battery=BatteryParams(max_current_per_cell_a=30.0)),
                   WingInit(airspeed_mps=0.0, alpha_rad=0.0, up_m=0.5, soc=0.8, settle_s=0.0), seed=0)
    w.hold_down(True)
    w.set_throttle(1.0)
    w.step(240)
    w.set_throttle(0.2)
    low = []
    for _ in range(120):
        w.step(1)
        low.append(w.state())
    if brake:
        assert min(s.current_a for s in low) < -1.0 and min(s.motor_current_a for s in low) < -1.0
    else:
        assert min(s.current_a for s in low) > 0.0 and min(s.motor_current_a for s in low) > -1e-9
    assert low[-1].rpm == pytest.approx(1100.0 * (low[-1].motor_voltage_v - low[-1].motor_current_a * 0.16), rel=0.02)


@pytest.mark.parametrize("brake", [False, True])
def test_esc_brake_config_reaches_the_model(brake):
    from experiments.simulation.config import load_config
    from experiments.simulation.vehicles import SixDofVehicles

    cfg = load_config(Path(__file__).resolve().parents[1] / "experiments" / "configs" / "imav2017.yaml",
                      ["model=jsbsim", f"jsbsim.esc_brake={str(brake).lower()}"])
    v = SixDofVehicles(cfg)
    assert [w.params.esc_brake for w in v.wings] == [brake] * len(cfg.aircraft)
    assert all(w._get("electrical/esc/brake") == float(brake) for w in v.wings)


def test_ground_strike_is_latched_inside_jsbsim_until_reset():
    # The runner looks at the strike at the log rate only: a touch between two looks must stay
    # visible. Strike, fly on without looking, lift the airframe clear: still latched; reset clears it.
    init = WingInit(up_m=3.0, alpha_rad=0.05, flight_path_rad=-0.35, throttle=0.0)
    w = JSBSimWing(WingParams(), init, seed=0)
    assert not w.ground_strike()
    w.step(240)  # 2 s: the descent reaches the ground within the first second
    w.set_flight_condition(11.0, 0.05, 0.0, 0.0, 0.05)  # airborne again, back at the start (3 m up)
    s = w.state()
    assert s.up_m > 2.5 and not s.ground_contact
    assert w.ground_strike() and s.ground_strike
    w.reset(WingInit())
    assert not w.ground_strike()
