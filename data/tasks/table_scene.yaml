# The table of table.yaml as an obstacle: a 0.6 x 0.9 m top, 0.75 m high, in the world frame.
objects:
  - name: table
    type: box
    size: [0.6, 0.9, 0.04]
    frame: world
    pose:
      position: [1.55, 0.0, 0.73]
      orientation: [0, 0, 0, 1]
