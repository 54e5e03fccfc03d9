# Tuning the sampled controller (docs/tuning.md, "Study results"): the paper's scenario with
# the ASMC sampled at 1 kHz (zero-order hold). With the paper's gains this loop diverges
# (docs/reproduction.md: the boundary-layer loop gain β̂/Φ is about 3e7 1/s, far above 1/T);
# a larger Φ and a smaller γ are needed. Use sample_period: 1.0e-4 for 10 kHz.
#   build/release/apps/rled tune diagrams/scenarios/paper_tune_1khz.yaml --out out/tune_1khz
name: paper_1khz
controller:
  sample_period: 1.0e-3

tuning:
  parameters:
    controller.lambda: {min: 2, max: 40}
    controller.phi: {min: 1.0e-3, max: 100, log: true}
    controller.gamma: {min: 1, max: 1.0e6, log: true}
  cost:
    ise_joint: 1
    voltage_effort: 1.0e-4
  constraints:
    peak_voltage: true
  algorithm:
    global: GN_DIRECT_L
    local: LN_BOBYQA
    searches: 4
  budget:
    max_evaluations: 160
  seed: 1
