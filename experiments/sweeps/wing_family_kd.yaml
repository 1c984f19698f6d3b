# The two members the family study breaks (README "The wing's unknowns"; wing_family_study.yaml): the
# 0.08 m winglets (wing15_wl08, Cn_beta 0.0085) and the heavy, small wing (wing15_heavy, dutch-roll damping
# 0.12) under guidance kd 0.6 swing their bank by 14-18 deg and mostly never converge. Here the guidance
# gain is lowered for them, with the kinematic model at the same gains beside (no airframe: what the gain
# itself costs; the member does not enter the kinematic model, so its two members' rows must agree).
# 2 scenarios x 2 members x 4 gains x 3 seeds = 48 runs of 150 s (24 of them 6-DOF).
# `dcfsim sweep experiments/sweeps/wing_family_kd.yaml --out runs/wing_family_kd --workers 2`
scenarios:
  jsbsim:
    base: ../configs/imav2017.yaml
    set: {model: jsbsim}
  kinematic:
    base: ../configs/imav2017.yaml
    set: {model: kinematic}
mode: grid
parameters:
  jsbsim.aircraft: [wing15_wl08, wing15_heavy]
  guidance.kd: [0.3, 0.4, 0.5, 0.6]
  seed: [1, 2, 3]
