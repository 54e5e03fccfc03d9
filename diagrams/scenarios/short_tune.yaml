# A short tuning problem for the tests (tests/diagrams/tuning/) and for trying `rled tune`
# in seconds: the paper's scenario cut to 1 s, λ, Φ and γ, a small budget.
#   build/release/apps/rled tune diagrams/scenarios/short_tune.yaml --out out/tune_short
name: short
duration_s: 1
steady_from_s: 0.5
log_period_s: 2.0e-3

tuning:
  parameters:
    controller.lambda: {min: 2, max: 40}
    controller.phi: {min: 1.0e-3, max: 1, log: true}
    controller.gamma: {min: 10, max: 1.0e6, log: true}
  cost:
    ise_joint: 1
  constraints:
    peak_voltage: true
    steady_e_inf_max_rad: 5.0e-3
  algorithm:
    global: GN_DIRECT_L
    local: LN_BOBYQA
    searches: 2
    global_fraction: 0.5
  budget:
    max_evaluations: 25
  seed: 1
