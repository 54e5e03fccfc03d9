# The 7-joint Franka Emika Panda-class arm under the paper's controller (docs/model.md §3–4:
# ASMC (55) with update law (52), λ = 10, Φ = 0.01, γ = 1e4, the paper's disturbances
# w_R = 1 sin 10t N·m and w_A = 1 sin 5t V) tracking an operational path from the ready
# posture (Franka's q = (0, −π/4, 0, −3π/4, 0, π/2, π/4)): the flange pointing down, a 0.1 m
# line, a full circle of radius 0.05 m, the line back, a hold (8 s). The redundancy is
# resolved by locking joint 3 at its ready value 0 (ik.lock; docs/manipulator.md,
# "Redundant arms"): the IK block works on the 6-joint chain with joint 3 rigid, through the
# numeric IK (LevenbergMarquardtIkSolver, no closed form), and its J is better conditioned
# along this path with joint 3 locked than with joint 7 (docs/robots.md). Arm and motors:
# diagrams/robots/panda.urdf and panda_motors.yaml (kinematics and inertias published,
# motors estimated).
#   rled simulate diagrams/scenarios/panda_operational.yaml
name: panda_operational

robot: {file: ../robots/panda.urdf, base: panda_link0, tip: panda_link8}
motors: {file: ../robots/panda_motors.yaml}

trajectory:               # flange pointing down (z along −z0): a line, a full circle, the line back, a hold
  kind: segments
  segments:
    - line: {start_position: [0.306890566593, 0, 0.590282052303], end_position: [0.406890566593, 0, 0.590282052303], start_rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], end_rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], duration: 2}
    - arc: {centre: [0.406890566593, 0.05, 0.590282052303], axis: [0, 0, 1], start_position: [0.406890566593, 0, 0.590282052303], angle: 6.283185307179586, start_rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], end_rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], duration: 3}
    - line: {start_position: [0.406890566593, 0, 0.590282052303], end_position: [0.306890566593, 0, 0.590282052303], start_rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], end_rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], duration: 2}
    - hold: {position: [0.306890566593, 0, 0.590282052303], rotation: [[0.7071067811865476, -0.7071067811865476, 0], [-0.7071067811865476, -0.7071067811865476, 0], [0, 0, -1]], duration: 1}

ik:
  lock: [panda_joint3]    # held at its initial.q value, 0

initial:
  q: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
