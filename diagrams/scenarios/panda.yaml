# A 7-joint Franka Emika Panda-class arm under the paper's controller (docs/model.md §3–4:
# ASMC (55) with update law (52), λ = 10, Φ = 0.01, γ = 1e4, the paper's disturbances
# w_R = 1 sin 10t N·m and w_A = 1 sin 5t V) on a joint-space path: quintic segments from the
# ready posture (Franka's q = (0, −π/4, 0, −3π/4, 0, π/2, π/4)) out to a reach and back,
# then a hold, every via point inside the joint limits. The same arm on an operational path,
# with joint 3 locked: panda_operational.yaml. Arm and motors: diagrams/robots/panda.urdf and
# panda_motors.yaml (kinematics and inertias published, motors estimated).
#   rled simulate diagrams/scenarios/panda.yaml
name: panda

robot: {file: ../robots/panda.urdf, base: panda_link0, tip: panda_link8}
motors: {file: ../robots/panda_motors.yaml}

trajectory:
  kind: joint
  via:
    - [0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398]
    - [0.6, -0.3, 0.3, -1.8, 0.4, 1.9, 1.2]
    - [-0.4, -0.5, -0.2, -2.2, -0.3, 1.4, 0.3]
    - [0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398]
  times: [0, 2.5, 5, 7]

initial:
  q: [0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398]

duration_s: 8
steady_from_s: 3
