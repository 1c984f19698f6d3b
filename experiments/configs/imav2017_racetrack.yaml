# The IMAV 2017 parade on a racetrack (issue 12): three 1.5 m flying wings at 11 m/s, stacked 10 m apart
# in altitude, on two 50 m straights 30 deg north of east joined by half circles of 25 m (100 m x 50 m
# overall), inside the 100 m field. The phase is the arc length along the racetrack (2 pi s / L,
# L = 257.1 m). Splay (a third of the lap apart): --set formation.graph.desired_phase_deg=[120,120].
# 6-DOF wing: --set model=jsbsim.
name: imav2017_racetrack
seed: 2017
model: kinematic
duration_s: 150.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: racetrack
  center_en_m: [0.0, 0.0]
  radius_m: 25.0      # the half circles
  straight_m: 50.0    # each straight
  rotation_deg: 30.0  # the straights, counter-clockwise from east
  direction: cw
guidance:
  ke: 1.0e-3
  kd: 0.6
  max_bank_deg: 40.0
formation:
  engage_s: 20.0
  # metres of radius of the circle of the same length (L / 2 pi = 40.9 m) per radian; the racetrack's
  # level sets are parallel (L + 2 pi u), so the gain needs no scaling; 15 rather than the circle's 10
  # because the longer lap slows the consensus by (30 / 40.9)^2
  gain_m_per_rad: 15.0
  # the innermost level set turns at 19 m: 33 deg of bank at 11 m/s, which leaves the 6-DOF wing 7 deg
  # below the 40 deg limit for the overshoot where the curvature steps at a join (with 8 m: 17 m, 36 deg,
  # and the wing sat at the limit on every half circle, so the splay's edges kept +-0.05 rad)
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
autopilot:            # 6-DOF only
  # the four curvature steps a lap are bank steps that throw the rudderless wing into its lightly damped
  # dutch roll; damped through the ailerons, the 6-DOF splay converges in 56-62 s (109-128 s without)
  yaw_damper_fraction: 0.5
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
