"""Brushless DC motor and fixed-pitch propeller of every wing, over arrays.

Owns the ``propulsion/engine/`` outputs, the propeller speed (the only propulsion state), and
the propulsion forces and moments about the CG (``forces/fb[xyz]-prop-lbs``,
``moments/[lmn]-prop-lbsft``). Reads the throttle position the flight controls left, the
air-relative body velocity, density, speed of sound and the inertial body rates that the
equations of motion computed, and the CG of massbalance.py. It never integrates the airframe.

Follows JSBSim 1.3:
- models/propulsion/FGBrushLessDCMotor.cpp: V = maxvolts x throttle-pos-norm, the current
  I = (V - rpm/Kv)/R (propulsion/engine/current-amperes), the shaft power
  (I - I0)/Kv x max(rpm, 1e-4) W (power-hp = W/745.7), handed to the propeller as W/1.3558 ft lbf/s
  (measured against jsbsim 1.3.3: not hp x 550).
- models/propulsion/FGPropeller.cpp (Calculate, GetPowerRequired): J = V/(D n) (V/D below
  0.01 rps), C_T and C_P from the tables (end values held), thrust C_T n^2 D^4 rho, power
  required C_P max(n, 0.01)^3 D^5 rho, the induced velocity of momentum theory, the helical
  tip Mach number, the reaction torque -sense P/max(omega, 0.01), the rpm integrated over the
  frame from the excess torque and held at >= 0, and the moment pqr_i x (T H) + T torque with
  H = (Ixx omega sense, 0, 0).
- models/propulsion/FGForce.cpp and FGThruster.cpp: the custom transform T from the thruster's
  orient (roll, pitch, yaw), the body force T (thrust, 0, 0) and the moment about the CG with
  the structural-to-body arm ((cg_x - x), (y - cg_y), (cg_z - z))/12.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from fdm.array6dof.functions import table1, parse_table_data

HPTOFTLBSSEC = 550.0  # FGJSBBase::hptoftlbssec
INCHTOFT = 1.0 / 12.0

ENGINE_OUTPUTS = ("propulsion/engine/propeller-rpm", "propulsion/engine/engine-rpm",
                  "propulsion/engine/thrust-lbs", "propulsion/engine/power-hp",
                  "propulsion/engine/current-amperes", "propulsion/engine/advance-ratio",
                  "propulsion/engine/thrust-coefficient", "propulsion/engine/propeller-power-ftlbps",
                  "propulsion/engine/propeller-torque-ftlb", "propulsion/engine/prop-induced-velocity_fps",
                  "propulsion/engine/helical-tip-Mach")
FORCE_OUTPUTS = ("forces/fbx-prop-lbs", "forces/fby-prop-lbs", "forces/fbz-prop-lbs",
                 "moments/l-prop-lbsft", "moments/m-prop-lbsft", "moments/n-prop-lbsft")
INPUTS = ("fcs/throttle-pos-norm", "velocities/u-aero-fps", "velocities/v-aero-fps", "velocities/w-aero-fps",
          "atmosphere/rho-slugs_ft3", "atmosphere/a-fps", "velocities/pi-rad_sec", "velocities/qi-rad_sec",
          "velocities/ri-rad_sec", "inertia/cg-x-in", "inertia/cg-y-in", "inertia/cg-z-in",
          "simulation/dt")


def thruster_transform(roll, pitch, yaw):
    """FGForce::UpdateCustomTransformMatrix: the thruster's frame to the body's."""
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([[cp * cy, sr * sp * cy - cr * sy, cr * cy * sp + sr * sy],
                     [cp * sy, sr * sp * sy + cr * cy, cr * sy * sp - sr * cy],
                     [-sp, sr * cp, cr * cp]], dtype=np.float64)


class Propulsion:
    """One brushless motor driving one propeller (the subset the aircraft use)."""

    def __init__(self, ac, store, tables):
        s = store
        self.enabled = bool(ac.engines)
        self.out_rows = np.array([s.add(n, 0.0, writable=n != "propulsion/engine/propeller-rpm")
                                  for n in ENGINE_OUTPUTS], dtype=np.int64)
        self.force_rows = np.array([s.add(n, 0.0, writable=False) for n in FORCE_OUTPUTS], dtype=np.int64)
        if not self.enabled:
            return
        e = ac.engines[0]
        m, p = e.motor, e.propeller
        for prop, v in (("fcs/throttle-cmd-norm", 0.0), ("fcs/throttle-pos-norm", 0.0),
                        ("fcs/mixture-cmd-norm", 0.0), ("fcs/mixture-pos-norm", 0.0)):
            s.add(prop, v)
        s.add("propulsion/engine/propeller-sense", p.sense, writable=False)
        self.in_rows = np.array([s.index[n] for n in INPUTS], dtype=np.int64)
        kt, vt = parse_table_data(p.c_thrust)
        kp, vp = parse_table_data(p.c_power)
        if kt != 1 or kp != 1:
            raise ValueError("propeller tables must be 1-D")
        self.t_ct = tables.add_1d(*vt)
        self.t_cp = tables.add_1d(*vp)
        d = p.diameter_ft
        self.par = np.array([
            m.max_volts, m.kv_rpm_per_v, m.coil_resistance_ohm, m.no_load_current_a,  # 0-3
            p.ixx_slugft2, d, d * d * d * d, d * d * d * d * d, p.gear_ratio, p.ct_factor, p.cp_factor,  # 4-10
            p.sense, 0.25 * d * d * math.pi,  # 11-12
            p.location_in[0], p.location_in[1], p.location_in[2],  # 13-15
        ], dtype=np.float64)
        self.T = thruster_transform(*p.orient_rad)
        self.tables = tables

    def run(self, P, ti, tf):
        if not self.enabled:
            P[self.force_rows] = 0.0
            return
        propeller(P, self.in_rows, self.out_rows, self.force_rows, self.par, self.T, ti, tf, self.t_ct, self.t_cp)


@njit(cache=True, error_model="numpy")
def propeller(P, inr, outr, fr, par, T, ti, tf, t_ct, t_cp):
    n = P.shape[1]
    max_volts, kv, rm, i0 = par[0], par[1], par[2], par[3]
    ixx, diam, d4, d5, gear, ctf, cpf, sense, area = par[4], par[5], par[6], par[7], par[8], par[9], par[10], \
        par[11], par[12]
    lx, ly, lz = par[13], par[14], par[15]
    nct, kct, dct = ti[t_ct, 1], ti[t_ct, 3], ti[t_ct, 5]
    ncp, kcp, dcp = ti[t_cp, 1], ti[t_cp, 3], ti[t_cp, 5]
    for i in range(n):
        rpm = P[outr[0], i]
        throttle = P[inr[0], i]
        ua, va, wa = P[inr[1], i], P[inr[2], i], P[inr[3], i]
        rho = P[inr[4], i]
        snd = P[inr[5], i]
        pi_, qi_, ri_ = P[inr[6], i], P[inr[7], i], P[inr[8], i]
        cgx, cgy, cgz = P[inr[9], i], P[inr[10], i], P[inr[11], i]
        dt = P[inr[12], i]
        # motor (FGBrushLessDCMotor::Calculate)
        erpm = rpm * gear
        volts = max_volts * throttle
        current = (volts - erpm / kv) / rm
        watts = (current - i0) / kv * max(erpm, 0.0001)
        hp = watts / 745.7
        # the propeller gets the shaft power in ft lbf/s converted with 1 ft lbf = 1.3558 J (not via hp)
        power = watts / 1.3558
        # propeller (FGPropeller::Calculate)
        vel = T[0, 0] * ua + T[1, 0] * va + T[2, 0] * wa
        rps = rpm / 60.0
        vtip = rps * diam * math.pi
        mach = math.sqrt(vtip * vtip + vel * vel) / snd
        if rps > 0.01:
            J = vel / (diam * rps)
        else:
            J = vel / diam
        cp = table1(tf, ncp, kcp, dcp, J) * cpf
        lrps = rps if rps >= 0.01 else 0.01
        preq = cp * lrps * lrps * lrps * d5 * rho
        avail = power - preq
        ct = table1(tf, nct, kct, dct, J) * ctf
        thrust = ct * rps * rps * d4 * rho
        v2 = vel * abs(vel) + 2.0 * thrust / (rho * area)
        if v2 > 0.0:
            vind = 0.5 * (-vel + math.sqrt(v2))
        else:
            vind = 0.5 * (-vel - math.sqrt(-v2))
        omega = rps * 2.0 * math.pi
        torque = -sense * power / max(0.01, omega)
        hx = ixx * omega * sense
        if omega > 0.01:
            excess = avail / omega
        else:
            excess = avail / 1.0
        new_rpm = (rps + ((excess / ixx) / (2.0 * math.pi)) * dt) * 60.0
        if new_rpm < 0.0:
            new_rpm = 0.0
        # forces and moments (FGForce::GetBodyForces); T H and T torque are along T's first column
        fx, fy, fz = T[0, 0] * thrust, T[1, 0] * thrust, T[2, 0] * thrust
        hbx, hby, hbz = T[0, 0] * hx, T[1, 0] * hx, T[2, 0] * hx
        mnx = qi_ * hbz - ri_ * hby + T[0, 0] * torque
        mny = ri_ * hbx - pi_ * hbz + T[1, 0] * torque
        mnz = pi_ * hby - qi_ * hbx + T[2, 0] * torque
        dx = INCHTOFT * (cgx - lx)
        dy = INCHTOFT * (ly - cgy)
        dz = INCHTOFT * (cgz - lz)
        P[fr[0], i] = fx
        P[fr[1], i] = fy
        P[fr[2], i] = fz
        P[fr[3], i] = mnx + (dy * fz - dz * fy)
        P[fr[4], i] = mny + (dz * fx - dx * fz)
        P[fr[5], i] = mnz + (dx * fy - dy * fx)
        P[outr[0], i] = new_rpm
        P[outr[1], i] = new_rpm * gear
        P[outr[2], i] = thrust
        P[outr[3], i] = hp
        P[outr[4], i] = current
        P[outr[5], i] = J
        P[outr[6], i] = ct
        P[outr[7], i] = preq
        P[outr[8], i] = torque
        P[outr[9], i] = vind
        P[outr[10], i] = mach
