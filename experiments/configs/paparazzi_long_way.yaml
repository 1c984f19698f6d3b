# The smallest config that shows Paparazzi's dcf module going the long way round (docs/flight-code.md):
# two aircraft on the 30 m circle, desired theta_1 - theta_2 = 120 deg, starting at -100 deg. The paper's law
# wraps the error to +140 deg; the module subtracts the offset after its wrap, e = -220 deg, and drives the
# pair the other way, 220 deg round, with u_r = +-38 m (no clip): one aircraft on a 68 m circle, the other's
# R + u_r under 1 m, so its guidance flies the 60 m safe-mode circle. Both aircraft then circle at 60-68 m,
# where their phase rates barely differ: the paper's law settles in 31 s, the module not within 100 s.
#   dcfsim run experiments/configs/paparazzi_long_way.yaml                          (the module)
#   dcfsim run experiments/configs/paparazzi_long_way.yaml --set formation.law=paper
name: paparazzi_long_way
seed: 24
model: kinematic
duration_s: 120.0
trajectory:
  type: circle
  radius_m: 30.0
  direction: cw
guidance:
  ke: 1.0e-3
  kd: 0.6
  max_bank_deg: 40.0
formation:
  engage_s: 5.0
  law: paparazzi      # and with it guidance.phi: paparazzi
  gain_m_per_rad: 10.0
  max_radius_change_m: 10.0
  period_s: 0.5
  graph:
    edges: [[1, 2]]
    desired_phase_deg: [120.0]
area:
  radius_m: 150.0
aircraft:
  - {id: 1, east_m: 29.544, north_m: 5.209, alt_m: 40.0, course_deg: 170.000, airspeed_mps: 11.0}
  - {id: 2, east_m: -10.261, north_m: 28.191, alt_m: 50.0, course_deg: 70.000, airspeed_mps: 11.0}
