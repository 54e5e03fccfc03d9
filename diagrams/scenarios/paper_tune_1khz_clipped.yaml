# The ASMC sampled at 1 kHz with its voltage clipped at V_max (the motors' drive limits),
# on the first 2 s of the paper's scenario (docs/tuning.md, "Study results"): unclipped, no
# gains in the box met the peak-voltage constraint at 1 kHz; clipped, the question is
# which gains track best within the drives.
#   build/release/apps/rled tune diagrams/scenarios/paper_tune_1khz_clipped.yaml --out out/tune_1khz_clipped
name: paper_1khz_clipped
duration_s: 2
steady_from_s: 1.5
controller:
  sample_period: 1.0e-3
  clip_voltage: true

tuning:
  parameters:
    controller.lambda: {min: 2, max: 40}
    controller.phi: {min: 1.0e-3, max: 100, log: true}
    controller.gamma: {min: 1, max: 1.0e6, log: true}
  cost:
    ise_joint: 1
    voltage_effort: 1.0e-4
  algorithm:
    global: GN_DIRECT_L
    local: LN_BOBYQA
    searches: 2
  budget:
    max_evaluations: 40
  seed: 1
