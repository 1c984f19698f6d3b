# Issue 19: three 1.5 m flying wings at 11 m/s on a trefoil, (60 m + 30 m cos 3w)(cos 2w, sin 2w), which
# crosses itself three times, inside the IMAV 2017 field (100 m radius; its tightest turn is 24 m). The
# singularity-free parametric field (arXiv 2012.01826) and a consensus on the virtual coordinates w
# (arXiv 2103.12372), equally spaced: a third of the path (285 m) apart, the path parametrised by arc
# length. Each aircraft holds its own altitude. 6-DOF wing: --set model=jsbsim.
name: trefoil
seed: 2017
model: kinematic
duration_s: 150.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: trefoil
  center_en_m: [0.0, 0.0]
  rotation_deg: 90.0
  params: {ring_m: 60.0, lobe_m: 30.0}
  parametrisation: arc_length
  direction: ccw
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
    desired_phase_deg: [120.0, 120.0]
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
