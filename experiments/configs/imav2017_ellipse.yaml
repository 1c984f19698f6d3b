# The IMAV 2017 parade on an ellipse (issue 12): three 1.5 m flying wings at 11 m/s, stacked 10 m apart
# in altitude, on a 90 m x 64 m ellipse with its long axis 30 deg north of east, inside the 100 m field.
# The phase is the arc length along the ellipse (2 pi s / L, L = 243.6 m), so the aircraft are spaced by
# arc length. Splay (a third of the lap apart): --set formation.graph.desired_phase_deg=[120,120].
# 6-DOF wing: --set model=jsbsim.
name: imav2017_ellipse
seed: 2017
model: kinematic
duration_s: 150.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: ellipse
  center_en_m: [0.0, 0.0]
  semi_axes_m: [45.0, 32.0]
  rotation_deg: 30.0  # the a axis, counter-clockwise from east
  direction: cw
guidance:
  ke: 1.0e-3
  kd: 0.6
  max_bank_deg: 40.0
formation:
  engage_s: 20.0
  # metres of radius of the circle of the same length (L / 2 pi = 38.8 m) per radian: the gain is
  # scaled by 2 pi / (dL/du) = 1.007 on this ellipse; 15 rather than the circle's 10 because the
  # longer lap (R 38.8 m instead of 30 m) slows the consensus by (30 / 38.8)^2
  gain_m_per_rad: 15.0
  # the innermost level set (39 m x 26 m) turns at 17.3 m at its ends: 35 deg of bank at 11 m/s
  max_radius_change_m: 6.0
  period_s: 0.5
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
