# Robust tuning (docs/tuning.md): the paper's scenario, the cost averaged over perturbed
# plants (motor R, L, K_t ±20 %, larger disturbances, band-limited noise with two seeds).
#   build/release/apps/rled tune diagrams/scenarios/paper_tune_robust.yaml --out out/tune_robust
name: paper

tuning:
  parameters:
    controller.lambda: {min: 2, max: 60}
    controller.phi: {min: 1.0e-4, max: 1, log: true}
    controller.gamma: {min: 10, max: 1.0e7, log: true}
  cost:
    ise_joint: 1
    voltage_effort: 1.0e-4
  constraints:
    peak_voltage: true
    steady_e_inf_max_rad: 1.0e-3
  robust:
    aggregate: worst      # the worst plant's cost; constraints are always worst case
    plants:
      - name: nominal
      - name: weak_motors
        scale: {motors.R: 1.2, motors.L: 1.2, motors.K_t: 0.8}
      - name: strong_motors
        scale: {motors.R: 0.8, motors.L: 0.8, motors.K_t: 1.2}
      - name: noisy
        scale: {disturbances.w_R.amplitude: 2, disturbances.w_A.amplitude: 2}
        set: {disturbances.w_R.noise.enabled: true, disturbances.w_R.noise.rms: [0.5, 0.5, 0.5, 0.2, 0.2, 0.2],
              disturbances.w_R.noise.seed: 7}
  algorithm:
    global: GN_DIRECT_L
    local: LN_BOBYQA
    searches: 4
  budget:
    max_evaluations: 120
  seed: 1
