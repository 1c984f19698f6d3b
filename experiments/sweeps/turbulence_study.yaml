# The turbulence study (docs/turbulence.md): turbulence_light.yaml (imav2017 in a steady 3 m/s wind from
# the west) at three MIL-F-8785C intensities, W20 = 3.85 (half of light), 7.7 (light) and 15.4 m/s
# (moderate), i.e. sigma_u = 0.61, 1.23 and 2.45 m/s at 50 m; the shared field in its three
# correlations; both models; 3 seeds (turbulence draw, GPS noise, radio, sensors): 54 runs of 150 s.
# `dcfsim sweep experiments/sweeps/turbulence_study.yaml --out runs/turbulence_study`
# `python -m experiments.apps.turbulence_study runs/turbulence_study docs/turbulence_study.png`
base: ../configs/turbulence_light.yaml
mode: grid
parameters:
  wind.turbulence.windspeed_20ft_mps: [3.85, 7.7, 15.4]
  wind.turbulence.correlation: [spatial, independent, identical]
  model: [kinematic, jsbsim]
  seed: [1, 2, 3]
