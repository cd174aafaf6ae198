# Two reachable task poses of the planar test arms, in the world frame.
tasks:
  - name: a
    position: [0.5, 0.2, 0.0]
    orientation: [0, 0, 0, 1]
  - name: b
    frame: tip
    position: [0.0, 0.1, 0.0]
    rpy: [0, 0, 1.57]
