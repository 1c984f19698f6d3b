# IMAV 2017 drone parade (paper, Section 5): three 1.5 m flying wings at 11 m/s rendezvous on a
# 30 m circle inside the allowed flying area, stacked 10 m apart in altitude.
name: imav2017
seed: 2017
model: kinematic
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
  kd: 0.6             # 1/s; 6-DOF imav2017 bank std 1.9 deg at 0.6, 2.1 at 0.7, 2.35 at 0.8; classic loops 29.3 s at 0.7, 77.9 s at 0.8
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
