# "How much does 5 m/s of wind change the synchronisation time, kinematic against 6-DOF, over 10 seeds?"
# imav2017 in still air and in 5 m/s from the west, both models, seeds 1-10 (40 runs; the 6-DOF runs take
# about half a minute each). The kinematic runs fly the roll lag fitted to the 6-DOF wing (roll_tau: auto,
# the default, as `dcfsim compare`'s; docs/sweeps.md). The answer is one call:
#   dcfsim sweep experiments/sweeps/wind_question.yaml --out runs/wind_question --workers 2
#   dcfsim stats runs/wind_question --by model --paired-by seed --diff wind.speed_mps
base: ../configs/imav2017.yaml
mode: grid
roll_tau: auto
parameters:
  wind.speed_mps: [0.0, 5.0]
  wind.from_deg: [270.0]   # from the west (imav2017.yaml has no wind)
  model: [kinematic, jsbsim]
  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
