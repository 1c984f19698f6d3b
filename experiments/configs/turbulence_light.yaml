# Wind study: imav2017 in a steady 3 m/s wind from the west with light MIL-F-8785C Dryden turbulence,
# one frozen field carried by the wind that every aircraft of both models flies through (docs/turbulence.md).
# Below 1000 ft the Dryden intensity follows the wind at 20 ft: 7.7 m/s (15 kt, the standard's light value) gives
# sigma_w = 0.1 W20 = 0.77 m/s and sigma_u = sigma_v = 1.23 m/s, L_w = 50 m and L_u = L_v = 202 m
# at the fleet's mean altitude of 50 m (JSBSim's own Dryden gives the same there).
# correlation: spatial (real air), independent (every aircraft its own draw), identical (all the same gusts).
name: turbulence_light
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
  kd: 0.6             # 1/s; 6-DOF imav2017 bank std 2.2 deg at 0.6, 2.7 at 0.7, 3.4 at 0.8; classic loops 36.7 s at 0.7, 59.4 s at 0.8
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
  speed_mps: 3.0
  from_deg: 270.0   # from the west
  turbulence:
    severity: light
    windspeed_20ft_mps: 7.7
    correlation: spatial
    form: milspec     # JSBSim's own filters, with source: jsbsim
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
kinematic:
  roll_tau_s: 0.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
