# IMAV 2017 launch (issue 33): the imav2017 rendezvous on the 30 m circle, then, once each aircraft's own
# neighbour table says the fleet is in step (every phase error within 0.05 rad for 10 s), each aircraft
# flies on until its own phase brings it to the circle's tangent point (0, 30) and leaves along a 600 m
# segment east, coordinated along it; at the segment's end it turns back to the circle and the formation
# re-forms. The area is enlarged to hold the segment. docs/missions.md.
name: imav2017_launch
seed: 2017
model: kinematic
duration_s: 270.0
dt_s: 0.02
log_dt_s: 0.1
trajectory:
  type: circle
  center_en_m: [0.0, 0.0]
  radius_m: 30.0
  direction: cw       # clockwise: at the circle's north point (0, 30) the aircraft head east
guidance:
  ke: 1.0e-3
  kd: 0.6
  max_bank_deg: 40.0
formation:
  engage_s: 20.0
  gain_m_per_rad: 10.0
  max_radius_change_m: 10.0
  period_s: 0.5
  convergence_tol_rad: 0.05
  graph:
    edges: [[1, 2], [2, 3]]
    desired_phase_deg: [0.0, 0.0]   # rendezvous: stacked 10 m apart in altitude
wind:
  speed_mps: 0.0
  from_deg: 0.0
area:
  center_en_m: [0.0, 0.0]
  radius_m: 700.0     # enlarged: the segment reaches 600.7 m from the centre
kinematic:
  roll_tau_s: 0.0
mission:
  blocks:
    - name: rendezvous
      path: trajectory
      formation: circle
      exit:
        - {synchronised: {tol_rad: 0.05, for_s: 10.0, fleet: true}, next: depart}
    - name: depart      # still on the circle, in formation, until the own phase reaches the tangent point
      path: trajectory
      formation: circle
      exit:
        - {point: {en_m: [0.0, 30.0], within_m: 3.0}, next: out}
    - name: out
      path: {type: segment, start_en_m: [0.0, 30.0], end_en_m: [600.0, 30.0]}
      formation: along_track
      along_track: {offsets_m: [0.0, 0.0], gain_per_s: 0.1, speed_authority: 0.15}
      exit:
        - {point: {en_m: [600.0, 30.0], within_m: 10.0}, next: return}
    - name: return      # the circle's field turns them back; the consensus re-forms the formation
      path: trajectory
      formation: circle
aircraft:
  - {id: 1, east_m: -60.0, north_m: 35.0, alt_m: 40.0, course_deg: 120.0, airspeed_mps: 11.0}
  - {id: 2, east_m: 45.0, north_m: -50.0, alt_m: 50.0, course_deg: 300.0, airspeed_mps: 11.0}
  - {id: 3, east_m: 15.0, north_m: 70.0, alt_m: 60.0, course_deg: 200.0, airspeed_mps: 11.0}
