# The paper's reference run (docs/model.md §4), spelled out in full. This is exactly
# rled::diagrams::PaperScenario(), the default of `rled simulate` (a test checks that
# the two are equal). A scenario file may give only the keys it changes: every other
# value comes from this scenario.
name: paper

robot:
  model: paper            # the 6-DOF arm of docs/model.md §1–2 (DH table, cylinder links)
  # Or a robot file: {file: arm.urdf, base: base_link, tip: tool0} (docs/robots.md). The
  # robot's number of joints n sizes every per-joint list below.

motors:                   # docs/model.md §2's table, one entry per joint [paper]
  R: [2, 2, 1.4, 0.07, 0.07, 0.07]                       # Ω
  L: [1.5e-3, 1.5e-3, 1.8e-3, 0.06e-3, 0.06e-3, 0.06e-3]  # H
  K_t: [33, 33, 15, 2.9, 2.9, 2.9]                       # N·m/A
  K_v_per_rpm: [3.8, 3.8, 1.7, 0.34, 0.34, 0.34]         # V/rpm (or K_v in V·s/rad)
  V_max: [100, 100, 100, 24, 24, 24]                     # V, reported against, not enforced
  J_m: [1.7, 1.7, 0.2, 0.2, 0.2, 0.2]                    # kg·m², rotor inertia (the paper's MM)
  N: [1, 1, 1, 1, 1, 1]                                  # gear ratio (the table is referred to the joints)
  I_max: [.inf, .inf, .inf, .inf, .inf, .inf]            # A, current limit; .inf: none
  # Or the whole set from a motors file: motors: {file: motors.yaml}.

plant:                    # factors on the simulated plant only; the controller keeps the model above
  motor_R_scale: [1, 1, 1, 1, 1, 1]
  motor_L_scale: [1, 1, 1, 1, 1, 1]
  motor_K_t_scale: [1, 1, 1, 1, 1, 1]
  link_mass_scale: [1, 1, 1, 1, 1, 1]   # each link's mass and rotational inertia

disturbances:             # docs/model.md §4 [paper]: amplitude ⊙ sin(frequency · t)
  w_R:                    # joint torque, N·m
    amplitude: [1, 1, 1, 1, 1, 1]
    frequency: 10         # rad/s
    noise:                # optional band-limited noise added to it
      enabled: false
      rms: [0, 0, 0, 0, 0, 0]
      f_min_hz: 0.1
      f_max_hz: 10
      num_components: 64
      seed: 0
  w_A:                    # armature voltage, V
    amplitude: [1, 1, 1, 1, 1, 1]
    frequency: 5
    noise:
      enabled: false
      rms: [0, 0, 0, 0, 0, 0]
      f_min_hz: 0.1
      f_max_hz: 10
      num_components: 64
      seed: 0

trajectory:
  # paper: docs/model.md §4's path (line, full circle, line, hold; 8 s). Or kind: segments
  # with a list of {line: {...}}, {arc: {...}}, {hold: {...}} (see docs/reproduction.md).
  # Or kind: joint, a joint-space path (no IK) through via points, n angles each (rad),
  # with one duration per segment (s) or one time per via point (times: [...]).
  kind: paper
  start_time: 0
  segments: []
  via: []
  durations: []

ik:
  solution: 2             # docs/model.md §1 numbering; the paper tracks solution 2
  unwrap_period_s: 0.1    # how often the IK block moves its 2π-branch reference (s)
  lock: []                # an arm of n > 6 joints: the n − 6 joints held fixed ([name, ...] or {name: rad})

controller:               # (55) with update law (52) [paper]
  type: asmc                 # asmc | pid | computed_torque (the baselines, for comparison)
  law: asmc-boundary-layer   # smc | asmc | asmc-boundary-layer
  use_reference_jerk: false  # false: jerk-free law, no q⃛_d
  lambda: 10                 # 1/s
  phi: 0.01                  # boundary layer Φ
  gamma: 1.0e4               # adaptation gain γ
  beta: 0                    # fixed gain (law smc only)
  beta_hat_initial: 0
  model: back-emf-consistent # none | back-emf-consistent | back-emf-literal | full
  input_matrix_error_amplitude: 0.4   # B^3 = (1 + 0.4 sin 10t) B3
  input_matrix_error_frequency: 10    # rad/s
  clip_voltage: false        # not clipped in the reference run
  sample_period: 0           # 0: continuous-time law; > 0: sampled, zero-order hold (s)
  pid:                       # type pid: v = -(kp e + ki ∫e + kd ė) [+ K_v q̇_d]
    kp: [200, 200, 200, 200, 200, 200]   # V/rad
    ki: [400, 400, 400, 400, 400, 400]   # V/(rad·s)
    kd: [2, 2, 2, 2, 2, 2]               # V·s/rad
    back_emf_feedforward: true
  computed_torque:           # type computed_torque: a* = q̈_d - kd ė - kp e, current loop
    kp: 400                  # 1/s²
    kd: 40                   # 1/s
    current_gain: 20         # V/A

initial:
  q: ik                   # ik: IK solution `ik.solution` of the initial pose; or n angles (rad)
  qdot: [0, 0, 0, 0, 0, 0]
  current: [0, 0, 0, 0, 0, 0]

integrator:               # the plant is stiff (docs/model.md §5): an implicit method
  name: cvode-bdf         # euler | rk4 | dopri54 | cvode-bdf | cvode-adams
  step_size: 1.0e-3       # s, euler and rk4 only
  relative_tolerance: 1.0e-6
  absolute_tolerance: 1.0e-9
  max_step: 0             # 0: unlimited
  initial_step: 0         # 0: automatic
  max_order: 0            # cvode-*: highest order, 0: the method's (BDF 5, Adams 12)
  max_error_test_failures: 20  # cvode-*: per step before giving up (CVODE's own default: 7)
  nonlinear_convergence_coefficient: 0.02  # cvode-*: Newton stops below this (0: CVODE's 0.1)

duration_s: 8
log_period_s: 1.0e-3      # 0: a sample after every integrator step
steady_from_s: 3          # the steady window for the error metrics starts here
max_joint_speed: 100      # rad/s: divergence guard of the arm

output:
  directory: out
  figures: true
