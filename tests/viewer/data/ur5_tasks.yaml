# Three pick poses on a bench 0.4 m high in front of the world origin, tool pointing down,
# for the viewer's end-to-end tests with the UR5.
tasks:
  - name: pick_left
    position: [0.55, 0.20, 0.45]
    rpy: [3.14159265, 0, 0]
  - name: pick_centre
    position: [0.60, 0.0, 0.45]
    rpy: [3.14159265, 0, 0]
  - name: pick_right
    position: [0.55, -0.20, 0.45]
    rpy: [3.14159265, 0, 0]
