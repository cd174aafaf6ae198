# Two task poses in front of the UR5-like arm, tool pointing down, in the world frame (the arm's
# base at the origin). Used by the `place --plot` end-to-end test.
tasks:
  - name: left
    position: [0.45, 0.15, 0.2]
    rpy: [3.14159265, 0, 0]
  - name: right
    position: [0.45, -0.15, 0.2]
    rpy: [3.14159265, 0, 0]
