# The designed gain checked on the map (docs/study.md, docs/gain_design.md): the two airframes on which no kd
# keeps the closed-loop dutch roll damped, flown as guidance.kd: auto flies them (the yaw damper it turns on,
# and its gains), beside the reference wing at its own; the same cells, turbulence, winds and draws as
# study_map.yaml. tests/test_study_map.py holds these kd values and damper settings to the rule's designs.
# `dcfsim study map experiments/sweeps/study_map_kd_auto.yaml --out runs/study_map_kd_auto --workers 2`
base: ../configs/turbulence_light.yaml
set:
  formation.convergence_tol_rad: 0.25   # as study_map.yaml
airframe_set:
  wing15_heavy: {autopilot.yaw_damper_fraction: 0.5}
  wing15_wl08: {autopilot.yaw_damper_fraction: 0.5}
wind_mps: [0.0, 3.0, 5.0, 7.0]
kd: [0.482, 0.527, 0.598]   # kd auto of wl08 (with the damper), heavy (with the damper) and wing15
airframes: [wing15_heavy, wing15_wl08, wing15]
models: [kinematic, array6dof]
seeds: 5
initial:
  distance_m: [40.0, 80.0]
