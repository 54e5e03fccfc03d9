# Robust tuning (docs/tuning.md): the paper's scenario, the worst cost over perturbed
# plants (link masses and motor R, L, K_t ±20 % in the simulated plant only, the
# controller keeping the nominal model; larger disturbances with band-limited noise).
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
      - name: heavy_arm_weak_motors
        scale: {plant.link_mass_scale: 1.2, plant.motor_R_scale: 1.2, plant.motor_L_scale: 1.2,
                plant.motor_K_t_scale: 0.8}
      - name: light_arm_strong_motors
        scale: {plant.link_mass_scale: 0.8, plant.motor_R_scale: 0.8, plant.motor_L_scale: 0.8,
                plant.motor_K_t_scale: 1.2}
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
