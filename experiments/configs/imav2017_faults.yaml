# IMAV 2017 rendezvous over a poor radio, with an aircraft that leaves and comes back:
# 30 % message loss, 0.2 s latency; aircraft 3 leaves the formation at 60 s (falls silent and holds
# on a circle beside the field's centre) and rejoins at 90 s. The others drop it after the 2 s
# timeout, stay synchronised between themselves, and the three converge again after the rejoin.
name: imav2017_faults
seed: 2017
model: kinematic
duration_s: 180.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: circle
  center_en_m: [0.0, 0.0]
  radius_m: 30.0
  direction: cw
guidance:
  ke: 1.0e-3
  kd: 0.6             # 1/s; 6-DOF imav2017 bank std 2.2 deg at 0.6, 2.7 at 0.7, 3.4 at 0.8; classic loops 36.7 s at 0.7, 59.4 s at 0.8
  max_bank_deg: 40.0
formation:
  mode: distributed
  engage_s: 20.0
  gain_m_per_rad: 10.0
  max_radius_change_m: 10.0
  period_s: 0.5
  timeout_s: 2.0
  convergence_tol_rad: 0.05
  graph:
    edges: [[1, 2], [2, 3]]
    desired_phase_deg: [0.0, 0.0]
network:
  latency_s: 0.2
  jitter_s: 0.02
  loss: 0.3
  range_m: 1000.0
  max_rate_hz: 50.0
gps:
  rate_hz: 4.0
  noise_m: 0.5
  latency_s: 0.05
faults:
  - {kind: leave, aircraft: 3, start_s: 60.0, end_s: 90.0, hold_center_en_m: [0.0, 62.0], hold_radius_m: 30.0}
wind:
  speed_mps: 0.0
  from_deg: 0.0
area:
  center_en_m: [0.0, 0.0]
  radius_m: 100.0
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
