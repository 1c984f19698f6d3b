# Issue 19: three 1.5 m flying wings at 11 m/s on a figure of eight (Lissajous 1:2, 180 m x 90 m; its tightest turn is 18.8 m) inside
# the IMAV 2017 field (100 m radius), flown with the singularity-free parametric field (arXiv 2012.01826)
# and coordinated by a consensus on their virtual coordinates w (arXiv 2103.12372), equally spaced in w:
# a third of the path apart. The path is parametrised by arc length, so that equal offsets in w are equal
# distances along it (183 m) and a constant-speed aircraft keeps a constant w rate. Each aircraft holds its
# own altitude (40, 50, 60 m); the path crosses itself at its centre. 6-DOF wing: --set model=jsbsim.
name: figure8
seed: 2017
model: kinematic
duration_s: 150.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: figure8
  center_en_m: [0.0, 0.0]
  rotation_deg: 0.0
  params: {a_m: 90.0, b_m: 45.0}   # x = a sin w, y = b sin 2w
  parametrisation: arc_length
  direction: ccw                   # along increasing w
guidance:
  field: parametric
  parametric:
    k_per_m: 0.05
    speed_authority: 0.2   # airspeed 8.8-13.2 m/s from the coordination term (docs/paths.md)
  kd: 0.6
  max_bank_deg: 40.0
formation:
  law: cpf
  engage_s: 20.0
  coordination_gain: 1.0
  max_coordination: 0.5
  period_s: 0.5
  convergence_tol_rad: 0.05
  graph:
    edges: [[1, 2], [2, 3]]
    desired_phase_deg: [120.0, 120.0]   # w_1 - w_2 and w_2 - w_3: equal spacing
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
