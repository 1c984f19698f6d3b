"""The fleet autopilot's compiled loop code: ``autopilot.loops`` over arrays of wings, one numba call a tick.

Owns the one array implementation of ``Autopilot.update`` + ``mix_elevons`` (bank loop with rate damping
and the yaw damper's washout, the pitch loop on the travel the aileron leaves, the classic altitude and
airspeed loops or the TECS, the integrators' anti-windup and clamps, the first call's filter
initialisation), and the sensors' arithmetic in front of it (truth + bias + std * draw, the draws made
in Python from the per-aircraft streams). ``autopilot.fleet.FleetAutopilot`` holds the constants and the
state and calls these kernels; the vehicles call ``sense_update`` through it.

Every result equals, bit for bit, what one ``Autopilot`` per wing returns for the same inputs: the same
float64 operations in the same order, wing by wing (``wing_update`` is the per-wing ``Autopilot.update``
written out on the state row). What keeps it so:
  * no ``fastmath`` (no reassociation, no fused multiply-add: LLVM contracts only under fastmath);
  * a clamp is two selects in ``loops.clamp``'s order (``lo if x < lo else hi if x > hi else x``: NaN
    passes, -0.0 stays); ``min``/``max`` are selects in Python's argument order;
  * ``math.cos``/``math.sin`` compile to calls of the C library's ``cos``/``sin``, the functions CPython's
    ``math`` calls (no SVML here: numba uses it only when Intel's SVML is installed, and the test
    ``test_kernel_trigonometry_is_the_math_modules`` checks the bits on this machine);
  * ``a += b * c`` is ``a + (b * c)`` as in Python.

Layouts (one row per wing): constants ``(n, NCONST)``, ``FleetAutopilot._wing_constants``'s tuple (16 common
values, then the classic loops' 9 or the TECS's 11, zero-padded); state ``(n, NSTATE)``: roll integral,
outer loop 1 integral (classic: altitude, TECS: total energy), outer loop 2 integral (airspeed; energy
balance), pitch integral, washout low-pass of r, low-passed climb rate, TECS's low-passed airspeed, its
previous value and the filtered airspeed rate.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from fdm.earth import G0_MPS2

NCONST = 27  # 16 common + 11 (TECS; the classic loops use 9)
NSTATE = 9


@njit(cache=True)
def _pi(ff, kp, e, i, ki, lo, hi, dt):
    """``loops.PI.update(e, dt, ff)`` on an integral value -> (clamped output, new integral)."""
    fk = ff + kp * e
    u = fk + i
    if lo < u < hi or (u >= hi and e < 0.0) or (u <= lo and e > 0.0):
        i += ki * e * dt
        u = fk + i
    return (lo if u < lo else hi if u > hi else u), i


@njit(cache=True)
def wing_update(dt, first, tecs, c, st, k, bank, alt_set, v_set, phi, theta, p, q, r, alt, airspeed, climb):
    """``Autopilot.update`` + ``mix_elevons`` of wing k (constants c[k], state st[k], updated in place)
    -> (elevator, aileron, throttle, elevon_left, elevon_right)."""
    mb = c[k, 0]
    # bank setpoint clamp
    bank = -mb if bank < -mb else mb if bank > mb else bank
    # roll: PIDRate(bank - phi, p) with the yaw damper's washout as feed-forward
    kr = c[k, 4]
    if kr != 0.0:  # Python's truth of a float (NaN is true)
        if first:
            st[k, 4] = r
        st[k, 4] += dt / (c[k, 5] + dt) * (r - st[k, 4])
        yff = -kr * (r - st[k, 4])
    else:
        yff = 0.0
    aileron, st[k, 0] = _pi(yff - c[k, 3] * p, c[k, 1], bank - phi, st[k, 0], c[k, 2], -1.0, 1.0, dt)
    # the pitch loop's range: the travel the aileron leaves, capped nose-up at max_elevator
    room = 1.0 - abs(aileron)
    maxe = c[k, 15]
    plo, phi_lim = -room, (maxe if maxe < room else room)
    cp = math.cos(phi)
    cphi = 0.5 if 0.5 > cp else cp
    pt, pff = c[k, 9], c[k, 12]
    if tecs:
        a05 = dt / (0.5 + dt)
        # airspeed low-passed, its rate a filtered difference of that
        if first:
            st[k, 6] = airspeed
        st[k, 6] += a05 * (airspeed - st[k, 6])
        vf = st[k, 6]
        if not first:
            st[k, 8] += dt / (1.0 + dt) * ((vf - st[k, 7]) / dt - st[k, 8])
        st[k, 7] = vf
        if first:
            st[k, 5] = climb
        st[k, 5] += a05 * (climb - st[k, 5])
        hd = st[k, 5]
        v = 1.0 if 1.0 > vf else vf
        mc = c[k, 26]
        h_dot_sp = c[k, 24] * (alt_set - alt)
        h_dot_sp = -mc if h_dot_sp < -mc else mc if h_dot_sp > mc else h_dot_sp
        v_dot_sp = c[k, 25] * (v_set - vf)
        e_h = (h_dot_sp - hd) / v
        e_v = (v_dot_sp - st[k, 8]) / G0_MPS2
        # total energy -> throttle
        u, st[k, 1] = _pi(0.0, c[k, 16], e_h + e_v, st[k, 1], c[k, 17], c[k, 18], c[k, 19], dt)
        throttle = c[k, 11] + u
        throttle = 0.0 if throttle < 0.0 else 1.0 if throttle > 1.0 else throttle
        # energy balance -> pitch
        u, st[k, 2] = _pi(0.0, c[k, 20], e_h - e_v, st[k, 2], c[k, 21], c[k, 22], c[k, 23], dt)
        theta_sp = pt + pff * (1.0 / cphi - 1.0) + u
    else:
        theta_sp = pt + pff * (1.0 / cphi - 1.0)
        if first:
            st[k, 5] = climb
        st[k, 5] += dt / (0.5 + dt) * (climb - st[k, 5])
        # altitude: PIDRate(altitude error, low-passed climb rate)
        u, st[k, 1] = _pi(0.0 - c[k, 18] * st[k, 5], c[k, 16], alt_set - alt, st[k, 1], c[k, 17], c[k, 19],
                          c[k, 20], dt)
        theta_sp += u
        # airspeed: PI
        u, st[k, 2] = _pi(0.0, c[k, 21], v_set - airspeed, st[k, 2], c[k, 22], c[k, 23], c[k, 24], dt)
        throttle = c[k, 11] + u
    minp, maxp = c[k, 13], c[k, 14]
    theta_sp = minp if theta_sp < minp else maxp if theta_sp > maxp else theta_sp
    # pitch: PIDRate(theta error, Euler pitch rate), trim as feed-forward, range from the mix
    theta_dot = q * cp - r * math.sin(phi)
    elevator, st[k, 3] = _pi(c[k, 10] - c[k, 8] * theta_dot, c[k, 6], theta_sp - theta, st[k, 3], c[k, 7], plo,
                             phi_lim, dt)
    throttle = 0.0 if throttle < 0.0 else 1.0 if throttle > 1.0 else throttle
    # mix_elevons (the aileron already within +-1: its clamp is the identity there, NaN included)
    ail = -1.0 if aileron < -1.0 else 1.0 if aileron > 1.0 else aileron
    room = 1.0 - abs(ail)
    el = -room if elevator < -room else room if elevator > room else elevator
    return elevator, aileron, throttle, el - ail, el + ail


@njit(cache=True)
def fleet_update(dt, first, tecs, c, st, bank, alt_set, v_set, sense, out):
    """Every wing's tick: setpoints (n,) each, sensed values ``sense`` (8, n) in ``FleetSense``'s order ->
    ``out`` (5, n): elevator, aileron, throttle, elevon_left, elevon_right."""
    for k in range(st.shape[0]):
        e, a, t, left, right = wing_update(dt, first, tecs, c, st, k, bank[k], alt_set[k], v_set[k], sense[0, k],
                                           sense[1, k], sense[2, k], sense[3, k], sense[4, k], sense[5, k],
                                           sense[6, k], sense[7, k])
        out[0, k] = e
        out[1, k] = a
        out[2, k] = t
        out[3, k] = left
        out[4, k] = right


@njit(cache=True)
def sense_update(dt, first, tecs, c, st, bank, alt_set, v_set, truth, cols, bias, std, draws, out):
    """``AttitudeSensors.sense`` then ``fleet_update``: truth (13, n) rows in ``JSBSimWing.sense()``'s order,
    ``cols`` the 8 sensed rows (``SENSE_COLUMNS``), bias (n, 3) on p, q, r, std (8,), this tick's standard
    normals ``draws`` (n, 8): sensed = truth (+ bias) + std * draw, in that order of operations."""
    for k in range(st.shape[0]):
        x0 = truth[cols[0], k] + std[0] * draws[k, 0]
        x1 = truth[cols[1], k] + std[1] * draws[k, 1]
        x2 = (truth[cols[2], k] + bias[k, 0]) + std[2] * draws[k, 2]
        x3 = (truth[cols[3], k] + bias[k, 1]) + std[3] * draws[k, 3]
        x4 = (truth[cols[4], k] + bias[k, 2]) + std[4] * draws[k, 4]
        x5 = truth[cols[5], k] + std[5] * draws[k, 5]
        x6 = truth[cols[6], k] + std[6] * draws[k, 6]
        x7 = truth[cols[7], k] + std[7] * draws[k, 7]
        e, a, t, left, right = wing_update(dt, first, tecs, c, st, k, bank[k], alt_set[k], v_set[k], x0, x1, x2,
                                           x3, x4, x5, x6, x7)
        out[0, k] = e
        out[1, k] = a
        out[2, k] = t
        out[3, k] = left
        out[4, k] = right


@njit(cache=True)
def mix_elevons_kernel(elevator, aileron, left, right):
    """``loops.mix_elevons`` elementwise into left, right."""
    for k in range(elevator.shape[0]):
        a = aileron[k]
        a = -1.0 if a < -1.0 else 1.0 if a > 1.0 else a
        room = 1.0 - abs(a)
        e = elevator[k]
        e = -room if e < -room else room if e > room else e
        left[k] = e - a
        right[k] = e + a


def mix_elevons_fleet(elevator, aileron) -> tuple[np.ndarray, np.ndarray]:
    """``loops.mix_elevons`` elementwise: left = e - a, right = e + a, the aileron first."""
    e = np.ascontiguousarray(np.atleast_1d(np.asarray(elevator, dtype=float)))
    a = np.ascontiguousarray(np.atleast_1d(np.asarray(aileron, dtype=float)))
    e, a = np.broadcast_arrays(e, a)
    e, a = np.ascontiguousarray(e), np.ascontiguousarray(a)
    left, right = np.empty_like(e), np.empty_like(e)
    mix_elevons_kernel(e, a, left, right)
    return left, right


@njit(cache=True)
def trig(x, out):
    """math.cos and math.sin of x into out (2, n): the kernels' trigonometry, for the tests."""
    for k in range(x.shape[0]):
        out[0, k] = math.cos(x[k])
        out[1, k] = math.sin(x[k])


__all__ = ["NCONST", "NSTATE", "fleet_update", "mix_elevons_fleet", "sense_update", "wing_update"]
