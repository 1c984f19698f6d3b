# imav2017 on the wing the 6-DOF model flew before issue 10, aircraft/wing15_zagi: the wing15 airframe
# on the Zagi's aerodynamics (Beard & McLain) with winglet terms added (aircraft/README.md), with the
# gains it was flown with: roll loop 10 rad/s, guidance kd 0.8, the full nose-up elevon travel (it
# trims at 12.4 deg), no yaw damper. For comparing the study's findings across the two aerodynamic models.
name: imav2017_zagi
seed: 2017
model: jsbsim
duration_s: 150.0
dt_s: 0.02            # integration step
log_dt_s: 0.1         # logging interval
trajectory:
  type: circle
  center_en_m: [0.0, 0.0]
  radius_m: 30.0
  direction: cw       # the paper's E circulates clockwise (Paparazzi s = +1)
guidance:
  ke: 1.0e-3          # 1/m^2 on phi = dx^2 + dy^2 - R^2 (Paparazzi's normalised ke = 1 is 1/R^2 = 1.1e-3)
  kd: 0.8             # 1/s; on jsbsim it flies alike up to 1.2, slows from 1.3, limit-cycles in bank from 1.6 (docs/gain_design.md)
  max_bank_deg: 40.0  # small-wing roll setpoint limit (0.6-0.8 rad)
formation:
  engage_s: 20.0      # the aircraft are on the circle by then
  gain_m_per_rad: 10.0
  max_radius_change_m: 10.0  # R/3: inner circle 20 m, bank 32 deg at 11 m/s (Paparazzi clips at 0.2 R)
  period_s: 0.5       # 2 Hz periodic task (paper, Section 4)
  convergence_tol_rad: 0.05
  graph:
    edges: [[1, 2], [2, 3]]
    desired_phase_deg: [0.0, 0.0]   # rendezvous
wind:
  speed_mps: 0.0
  from_deg: 0.0
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
kinematic:
  roll_tau_s: 0.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
jsbsim:
  aircraft: wing15_zagi
autopilot:
  roll_wn: 10.0       # rad/s; at 7 its dutch roll (zeta 0.18, 3.1 rad/s) kept a 30 deg bank step 2-5 deg off for 2.4 s
  max_elevator: 1.0   # the stop: it trims at 12.4 deg trailing edge up at 11 m/s and 25 deg at 7.8 m/s
  yaw_damper_fraction: 0.0  # it flew without
