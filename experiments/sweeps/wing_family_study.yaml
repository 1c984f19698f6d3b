# The family study (issue 18; aircraft/README.md "A family of plausible wings", README "The wing's
# unknowns"): every 6-DOF finding that rests on the wing's guessed geometry, flown over the family of
# plausible wings aircraft/derive_wing15.py writes (aircraft/wing15 the central member), 3 seeds
# (GPS noise, radio, sensors; the turbulence draw): 5 scenarios x 9 members x 3 seeds = 135 runs of 150 s.
# Each member flies the autopilot designed from its own trimmed linear model (the design cache keys on
# its files). `scenario` is the slowest axis, then the member, then the seed.
# `dcfsim sweep experiments/sweeps/wing_family_study.yaml --out runs/wing_family --workers 2`
# `python -m experiments.apps.family_study runs/wing_family`
scenarios:
  imav2017_tecs:
    base: ../configs/imav2017.yaml
    set: {model: jsbsim}
  imav2017_classic:
    base: ../configs/imav2017.yaml
    set: {model: jsbsim, autopilot.vertical: classic}
  racetrack_damper:
    base: ../configs/imav2017_racetrack.yaml
    set: {model: jsbsim}   # the config flies autopilot.yaw_damper_fraction 0.5
  racetrack_no_damper:
    base: ../configs/imav2017_racetrack.yaml
    set: {model: jsbsim, autopilot.yaw_damper_fraction: 0.0}
  turbulence_light:
    base: ../configs/turbulence_light.yaml   # MIL-F-8785C light, one spatial field, steady 3 m/s wind
    set: {model: jsbsim}
mode: grid
parameters:
  jsbsim.aircraft: [wing15, wing15_wl08, wing15_wl20, wing15_elsmall, wing15_ellarge, wing15_light,
                    wing15_heavy, wing15_sm05, wing15_sm10]
  seed: [1, 2, 3]
