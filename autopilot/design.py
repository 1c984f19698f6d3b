"""Autopilot gain design by successive loop closure on the trimmed linear model of the wing.

Owns the design rules (Beard & McLain, Small Unmanned Aircraft, ch. 6) and their targets. Each
inner loop is reduced to the low-order transfer function its linear-model coefficients give, and
its gains are placed for a stated natural frequency and damping; each outer loop is made several
times slower than the loop it drives (bandwidth separation), so the inner loop looks like unity.

    roll:      phi/da       = a_phi2 / (s (s + a_phi1))          a_phi1 = -Lp, a_phi2 = L_da
    pitch:     theta/de     = a_th3 / (s^2 + a_th1 s + a_th2)      a_th1 = -Mq, a_th2 = -M_theta (via alpha), a_th3 = M_de
    altitude:  h/theta      ~ V / s                                 (theta loop closed, DC gain K_theta),
               damped by the sensed climb rate (kd K V = climb_rate_wn)
    airspeed:  V/dt         = a_V2 / (s + a_V1)                      a_V1 = -Xu, a_V2 = dV_dot/d throttle

The coefficients come from finite differences of the JSBSim wing (``fdm.jsbsim_wing`` through
``coefficients_from_wing``); the rules below are pure functions, tested on their own.
"""

from __future__ import annotations

from dataclasses import dataclass

from autopilot.loops import Gains


@dataclass(frozen=True)
class PlantCoefficients:
    """Low-order plant coefficients at the design trim (SI, radians, normalised surfaces)."""

    airspeed_mps: float
    a_phi1: float  # 1/s, roll damping -Lp
    a_phi2: float  # rad/s^2 per unit aileron
    a_th1: float  # 1/s, pitch damping
    a_th2: float  # 1/s^2, pitch stiffness
    a_th3: float  # rad/s^2 per unit elevator
    a_v1: float  # 1/s, speed damping
    a_v2: float  # m/s^2 per unit throttle
    pitch_trim_rad: float
    elevator_trim: float
    throttle_trim: float
    alpha_trim_rad: float
    # the lateral set (v, p, r, phi) of the linear model and its aileron column, for the yaw damper;
    # None: reduced coefficients only (no yaw damper can be designed)
    lateral_a: tuple[tuple[float, ...], ...] | None = None
    lateral_b: tuple[float, ...] | None = None


@dataclass(frozen=True)
class DesignTargets:
    """Stated targets: natural frequencies (rad/s), damping ratios, separations and limits."""

    # bank 0 -> 30 deg must settle to 2 deg within 2 s. The wing's adverse yaw (Cn_p -0.07 against
    # Cn_beta 0.012 at cruise) throws 20 deg of sideslip in that step, and its dutch roll (zeta 0.15,
    # 3.2 rad/s, no rudder) rolls it back through Cl_beta -0.08: at 10 rad/s the bank overshot to
    # 36 deg and settled in 2.7 s, at 12 in 2.3 s, at 14 in 1.95 s, at 16 in 1.5 s (measured). The fitted
    # first-order roll lag stays near 0.13 s whatever the gain (the sideslip's share).
    roll_wn: float = 16.0
    roll_zeta: float = 0.8
    roll_ki_fraction: float = 0.1  # integral zero a decade below the crossover
    # above the airframe's short period (|lambda| ~ 10.6 rad/s); in a bank the dutch roll's yaw shows
    # in the Euler pitch angle, and a stiffer pitch loop lets it move the nose less (2-6 deg swings
    # at 16 rad/s against 0-9 deg at 13, in a 30 deg bank)
    pitch_wn: float = 16.0
    pitch_zeta: float = 0.7
    pitch_ki_fraction: float = 0.1
    altitude_wn: float = 0.6  # 20x below the pitch loop; a 10 m step settles within ~10 s
    altitude_zeta: float = 0.9
    # classic loop: the sensed climb rate (low-passed 0.5 s) fed back to pitch, kd = climb_rate_wn / (K V),
    # i.e. the rate feedback alone would close a climb-rate loop at 1 rad/s. h/theta ~ K V / s leaves out
    # the flight path's lag and the phugoid (0.97 rad/s, zeta 0.14): holding the altitude with the
    # attitude alone, the wing's bank swung +-16 deg round the imav2017 circle under the classic loops
    # and never converged; with the damping 2-3 deg. The TECS's pitch channel gets the same term
    # (tecs_balance_kp; it was 1, i.e. 1/V a m/s). The altitude PI stays placed on K V / s: placing it
    # on the damped plant instead triples kp and the baro noise with it.
    climb_rate_wn: float = 1.0
    speed_wn: float = 0.8
    speed_zeta: float = 1.0
    # nose-up elevator authority (normalised, 0.35 = 8.75 deg trailing edge up): the wing trims at 6.1 deg
    # at its lift-limited stall (aircraft-report), 2.2 deg at cruise. With the stop (25 deg) available a
    # pitch-attitude loop held it in a deep stall after a lateral upset (nose 40-60 deg down, alpha
    # 32 deg, full up elevon, classic loops, imav2017); capped, it cannot. wing15_zagi (12.4 deg at
    # cruise) needs the stop: 1.0.
    max_elevator: float = 0.35
    # yaw damping through the ailerons (no rudder): aileron -= kr (r - washout(r)). The wing's dutch roll
    # (zeta 0.15 open loop, 0.25 with the roll loop closed) is damped through the roll it couples to:
    # kr is this fraction of the gain that maximises the closed-loop dutch-roll damping on the linear
    # lateral model with the roll loop, the servo lag and the control tick (at the optimum, 1.09 here,
    # zeta 0.45); 0.5 is a gain margin of 2 to an optimum that moves with the bank and the sideslip the
    # wings-level model leaves out (flown at 1.0 the racetrack splay took 116 s). Off (0) by default: it
    # costs the 30 deg bank step its settling (2.47 s to 2 deg against 1.52 s, the 2 s above), and only
    # the racetrack's curvature steps need it (configs/imav2017_racetrack.yaml: 0.5).
    yaw_damper_fraction: float = 0.0
    yaw_damper_washout_s: float = 0.5  # passes the dutch roll (3 rad/s), removes the steady turn's r
    servo_lag_s: float = 0.03  # the elevon servos' first-order lag (aircraft/README.md)
    control_period_s: float = 1.0 / 60.0  # one control tick of delay


def design_gains(c: PlantCoefficients, t: DesignTargets = DesignTargets()) -> Gains:
    # roll: closed loop s^2 + (a1 + a2 kd) s + a2 kp = s^2 + 2 zeta wn s + wn^2
    roll_kp = t.roll_wn**2 / c.a_phi2
    roll_kd = max(0.0, (2.0 * t.roll_zeta * t.roll_wn - c.a_phi1) / c.a_phi2)
    roll_ki = t.roll_ki_fraction * t.roll_wn * roll_kp
    # pitch: s^2 + (a1 + a3 kd) s + (a2 + a3 kp)
    if t.pitch_wn**2 <= c.a_th2:
        raise ValueError(f"pitch_wn {t.pitch_wn} rad/s is below the airframe's pitch stiffness sqrt({c.a_th2:.1f})")
    pitch_kp = (t.pitch_wn**2 - c.a_th2) / c.a_th3
    pitch_kd = max(0.0, (2.0 * t.pitch_zeta * t.pitch_wn - c.a_th1) / c.a_th3)
    pitch_ki = t.pitch_ki_fraction * t.pitch_wn * pitch_kp
    k_theta_dc = c.a_th3 * pitch_kp / (c.a_th2 + c.a_th3 * pitch_kp)
    # altitude: h/theta_sp ~ K V / s, PI -> s^2 + K V kp s + K V ki
    w_h = t.altitude_wn
    kv = k_theta_dc * c.airspeed_mps
    alt_kp = 2.0 * t.altitude_zeta * w_h / kv
    alt_ki = w_h**2 / kv
    alt_kd = t.climb_rate_wn / kv
    # the TECS's pitch channel acts on (h_dot error) / V: the same climb-rate damping is kp = climb_rate_wn / K
    tecs_balance_kp = t.climb_rate_wn / k_theta_dc
    # airspeed: PI on a first-order plant -> s^2 + (a1 + a2 kp) s + a2 ki
    speed_kp = max(0.0, (2.0 * t.speed_zeta * t.speed_wn - c.a_v1) / c.a_v2)
    speed_ki = t.speed_wn**2 / c.a_v2
    # in a bank the lift must grow by 1/cos(phi): about alpha_trim more angle of attack per unit of (1/cos - 1)
    pitch_ff = c.alpha_trim_rad
    roll_kr = 0.0
    if t.yaw_damper_fraction > 0.0 and c.lateral_a is not None:
        roll_kr = t.yaw_damper_fraction * yaw_damper_optimum(c, roll_kp, roll_kd, t)[0]
    return Gains(
        roll_kp=roll_kp, roll_ki=roll_ki, roll_kd=roll_kd,
        pitch_kp=pitch_kp, pitch_ki=pitch_ki, pitch_kd=pitch_kd,
        alt_kp=alt_kp, alt_ki=alt_ki, alt_kd=alt_kd, tecs_balance_kp=tecs_balance_kp,
        speed_kp=speed_kp, speed_ki=speed_ki,
        pitch_trim_rad=c.pitch_trim_rad, elevator_trim=c.elevator_trim, throttle_trim=c.throttle_trim,
        pitch_ff_per_rad_bank=pitch_ff, max_elevator=t.max_elevator,
        roll_kr=roll_kr, yaw_washout_s=t.yaw_damper_washout_s,
    )


def lateral_closed_loop(c: PlantCoefficients, roll_kp: float, roll_kd: float, kr: float,
                        t: DesignTargets = DesignTargets()):
    """Eigenvalues of the lateral linear model (v, p, r, phi) with the roll PD loop and the yaw damper
    closed through the servo lag and a first-order Pade approximation of one control tick:
    aileron command = -kp phi - kd p - kr (r - w), w' = (r - w) / washout."""
    import numpy as np

    a = np.array(c.lateral_a, dtype=float)
    b = np.array(c.lateral_b, dtype=float)
    V, P, R, PHI, W, S, D = range(7)  # plant, washout, servo position, delay state
    m = np.zeros((7, 7))
    m[:4, :4] = a
    m[:4, S] = b
    m[W, R], m[W, W] = 1.0 / t.yaw_damper_washout_s, -1.0 / t.yaw_damper_washout_s
    cmd = np.zeros(7)
    cmd[PHI], cmd[P], cmd[R], cmd[W] = -roll_kp, -roll_kd, -kr, kr
    two_t = 2.0 / t.control_period_s  # delayed command y = 2 d - cmd, d' = (2/T)(cmd - d)
    m[D] += two_t * cmd
    m[D, D] -= two_t
    y = -cmd
    y[D] += 2.0
    m[S] += y / t.servo_lag_s
    m[S, S] -= 1.0 / t.servo_lag_s
    return np.linalg.eigvals(m)


def dutch_roll_damping(eigenvalues) -> float:
    """Damping ratio of the least damped oscillatory pair below 8 rad/s (the dutch roll's)."""
    z = [-e.real / abs(e) for e in eigenvalues if e.imag > 1e-6 and abs(e) < 8.0]
    return min(z) if z else 1.0


def yaw_damper_optimum(c: PlantCoefficients, roll_kp: float, roll_kd: float,
                       t: DesignTargets = DesignTargets()) -> tuple[float, float, float]:
    """(kr, zeta) at the yaw-damper gain that maximises the closed-loop dutch-roll damping (0-3 in steps of
    0.01), and zeta without the damper."""
    best = (0.0, dutch_roll_damping(lateral_closed_loop(c, roll_kp, roll_kd, 0.0, t)))
    zeta0 = best[1]
    for i in range(1, 301):
        kr = 0.01 * i
        z = dutch_roll_damping(lateral_closed_loop(c, roll_kp, roll_kd, kr, t))
        if z > best[1]:
            best = (kr, z)
    return best[0], best[1], zeta0


def closed_loop_poles(c: PlantCoefficients, g: Gains) -> dict[str, tuple[complex, complex]]:
    """Poles of the reduced roll, pitch and speed loops with the designed P/D gains (for the report)."""

    def roots(b: float, k: float) -> tuple[complex, complex]:
        d = complex(b * b - 4.0 * k) ** 0.5
        return ((-b + d) / 2.0, (-b - d) / 2.0)

    return {
        "roll": roots(c.a_phi1 + c.a_phi2 * g.roll_kd, c.a_phi2 * g.roll_kp),
        "pitch": roots(c.a_th1 + c.a_th3 * g.pitch_kd, c.a_th2 + c.a_th3 * g.pitch_kp),
        "speed": roots(c.a_v1 + c.a_v2 * g.speed_kp, c.a_v2 * g.speed_ki),
    }


def natural_frequency(p: complex) -> float:
    return abs(p)


def damping(p: complex) -> float:
    return -p.real / abs(p) if abs(p) > 0 else 1.0




def coefficients_from_linear_model(A, B, airspeed_mps: float, pitch_trim_rad: float, elevator_trim: float,
                                   throttle_trim: float, alpha_trim_rad: float) -> PlantCoefficients:
    """Read the low-order coefficients off A, B (x = u, v, w, p, q, r, phi, theta; u = e, a, t)."""
    U, W, P, Q = 0, 2, 3, 4
    E, AIL, T = 0, 1, 2
    lat = (1, 3, 5, 6)  # v, p, r, phi
    return PlantCoefficients(
        airspeed_mps=airspeed_mps,
        a_phi1=-A[P, P], a_phi2=B[P, AIL],
        a_th1=-A[Q, Q], a_th2=-A[Q, W] * airspeed_mps, a_th3=B[Q, E],  # M_alpha = M_w V
        a_v1=-A[U, U], a_v2=B[U, T],
        pitch_trim_rad=pitch_trim_rad, elevator_trim=elevator_trim, throttle_trim=throttle_trim,
        alpha_trim_rad=alpha_trim_rad,
        lateral_a=tuple(tuple(float(A[i, j]) for j in lat) for i in lat),
        lateral_b=tuple(float(B[i, AIL]) for i in lat),
    )


def closed_loop_bank_step(A, B, g: Gains, bank_rad: float, dt_s: float, steps: int, substeps: int = 2,
                          servo_lag_s: float = 0.03, servo_rate: float = 16.0, states: bool = False,
                          effectiveness=None):
    """Bank (rad) at the end of each control tick after a bank step, from the full linear model with the
    designed roll and pitch loops closed (throttle held), the yaw damper with them: the independent truth
    for the 6-DOF roll lag.

    x = u, v, w, p, q, r, phi, theta (A, B as ``fdm.linmodel``; inputs elevator, aileron, throttle,
    normalised). The loops run as the autopilot's do: once a tick on the state at its start, with its
    limits (aileron within +-1, the roll integral stopped while saturated; the elevator within the
    travel the aileron leaves), the command held over the tick. The elevons are the model's servos:
    first-order lag ``servo_lag_s`` then a rate limit (``servo_rate``, travel per second: 400 deg/s over
    25 deg), stepped at the FDM rate (``substeps`` a tick), the airframe exact for a held deflection.
    Unlike 2 zeta / wn of the reduced roll loop this keeps the sideslip (adverse yaw, dutch roll,
    dihedral effect), the tick's delay and the saturation of a large step. ``states``: the whole state at
    the end of each tick (steps x 8) instead of the bank.

    ``effectiveness``: (positions, effective), each elevon's effective deflection against its position in
    normalised travel (``fdm.linmodel.elevon_effectiveness``: a derived wing's large-throw loss, DATCOM K').
    The airframe then takes each elevon's effective deviation from the trim, over the table's slope at the
    trim (which B already holds), instead of its deviation: a 20 deg step throws the elevons past 10 deg,
    where the loss begins. None: the deflection as it is.
    """
    import numpy as np
    from scipy.linalg import expm

    from autopilot.loops import PIDRate, Washout, mix_elevons

    P, Q, R, PHI, THETA = 3, 4, 5, 6, 7
    n = A.shape[0]
    h = dt_s / substeps
    M = np.zeros((n + 2, n + 2))
    M[:n, :n] = A
    M[:n, n:] = B[:, :2]
    E = expm(M * h)
    Ad, Bd = E[:n, :n], E[:n, n:]
    roll = PIDRate(g.roll_kp, g.roll_ki, g.roll_kd, -1.0, 1.0)
    pitch = PIDRate(g.pitch_kp, g.pitch_ki, g.pitch_kd, -1.0, 1.0)
    washout = Washout(g.yaw_washout_s)
    x = np.zeros(n)
    servo = np.array([0.0, 0.0])  # left, right elevon deviations from trim (normalised)
    a_lag = 1.0 - np.exp(-h / servo_lag_s)
    if effectiveness is not None:
        pos, eff = (np.asarray(v, dtype=float) for v in effectiveness)
        t0, d = g.elevator_trim, 1e-4
        f0 = np.interp(t0, pos, eff)
        slope = (np.interp(t0 + d, pos, eff) - np.interp(t0 - d, pos, eff)) / (2 * d)

        def effective(s):
            return (np.interp(s + t0, pos, eff) - f0) / slope
    else:
        def effective(s):
            return s
    out = []
    for _ in range(steps):
        yaw_ff = -g.roll_kr * washout.update(x[R], dt_s) if g.roll_kr else 0.0
        aileron = roll.update(bank_rad - x[PHI], x[P], dt_s, yaw_ff)
        room = 1.0 - abs(aileron)
        pitch.pi.lo, pitch.pi.hi = -room - g.elevator_trim, min(room, g.max_elevator) - g.elevator_trim
        elevator = pitch.update(-x[THETA], x[Q], dt_s)  # about its trim; theta_dot = q at phi 0
        left, right = mix_elevons(elevator + g.elevator_trim, aileron)
        cmd = np.array([left, right]) - g.elevator_trim
        for _ in range(substeps):
            step = np.clip(a_lag * (cmd - servo), -servo_rate * h, servo_rate * h)
            servo = servo + step
            e = effective(servo)
            de, da = (e[0] + e[1]) / 2.0, (e[1] - e[0]) / 2.0
            x = Ad @ x + Bd @ np.array([de, da])
        out.append(x.copy() if states else x[PHI])
    return np.array(out)
