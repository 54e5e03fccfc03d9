# A 6-joint arm of no closed-form class (offset_wrist.urdf: a wrist that is not spherical)
# under the paper's controller tracking an operational path: the tool pointing down, a 0.1 m
# line, a full circle of radius 0.05 m, the line back, a hold (8 s). The IK block uses the
# numeric solver (LevenbergMarquardtIkSolver; docs/robots.md, "Which IK"), seeded with its
# unwrap reference; q(0) is that solver's solution of the first pose from a zero seed.
# Motors: myarm's (the joints are named alike).
#   rled simulate tests/diagrams/data/offset_wrist.yaml
name: offset_wrist

robot: {file: offset_wrist.urdf, base: base_link, tip: tool0}
motors: {file: myarm_motors.yaml}

trajectory:               # tool pointing down (z along −z0): a line, a full circle, the line back, a hold
  kind: segments
  segments:
    - line: {start_position: [0.55, -0.05, 0.41], end_position: [0.65, -0.05, 0.41], start_rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], end_rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], duration: 2}
    - arc: {centre: [0.65, 0.0, 0.41], axis: [0, 0, 1], start_position: [0.65, -0.05, 0.41], angle: 6.283185307179586, start_rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], end_rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], duration: 3}
    - line: {start_position: [0.65, -0.05, 0.41], end_position: [0.55, -0.05, 0.41], start_rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], end_rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], duration: 2}
    - hold: {position: [0.55, -0.05, 0.41], rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, -1]], duration: 1}
