# Issue 19: the IMAV 2017 parade of configs/imav2017.yaml (three 1.5 m flying wings at 11 m/s rendezvous on
# the 30 m circle, stacked 10 m apart, engage at 20 s) flown with the singularity-free parametric field of
# the circle, f(w) = 30 (cos w, sin w), and the consensus on the virtual coordinates w (law cpf) in place
# of the implicit field and the radius consensus. Compared with imav2017 in docs/paths.md.
name: imav2017_parametric
seed: 2017
model: kinematic
duration_s: 150.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: circle
  center_en_m: [0.0, 0.0]
  radius_m: 30.0
  direction: cw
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
    desired_phase_deg: [0.0, 0.0]   # rendezvous
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
