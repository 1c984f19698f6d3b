# Issue 19: three 1.5 m flying wings at 11 m/s on a 3-D Lissajous path: the 180 m x 90 m figure of eight of
# configs/figure8.yaml with its altitude swinging 10 m either side of 50 m once a lap (x = -90 sin w,
# y = -45 sin 2w, z = 50 + 10 cos w), so that the two branches cross 20 m apart in height. The field's
# vertical component is the climb handed to the altitude hold (docs/paths.md). Equally spaced in w
# (arc length), coordinated by the consensus on w. 6-DOF wing: --set model=jsbsim.
name: lissajous3d
seed: 2017
model: kinematic
duration_s: 150.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: lissajous3d
  center_en_m: [0.0, 0.0]
  alt_m: 50.0
  rotation_deg: 0.0
  params: {a_m: 90.0, b_m: 45.0, c_m: 10.0, nx: 1, ny: 2, nz: 1, phase_x_deg: 90.0, phase_y_deg: 90.0,
           phase_z_deg: 0.0}
  parametrisation: arc_length
  direction: ccw
guidance:
  field: parametric
  parametric:
    k_per_m: 0.05
    speed_authority: 0.1   # airspeed 9.9-12.1 m/s: the wing climbs 1.5 m/s in a 35 deg bank at 9.9, not at 8.8 (docs/paths.md)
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
    # equal spacing in the order the starts put the aircraft along the path (their first w: 2.3, 3.9, 5.7 rad);
    # [120, 120], the other order, starts 2.6 and 2.4 rad away and takes over 150 s at 10 % speed authority
    desired_phase_deg: [-120.0, -120.0]
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 45.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 55.0, course_deg: 200.0, airspeed_mps: 11.0}
