# Four pick poses on a table top 0.75 m high, 1.5 m in front of the world origin, in the world
# frame. The tool's z axis points down onto the table (roll = pi). Used by scripts/demo.sh.
tasks:
  - name: front_left
    position: [1.40, 0.25, 0.80]
    rpy: [3.14159265, 0, 0]
  - name: front_right
    position: [1.40, -0.25, 0.80]
    rpy: [3.14159265, 0, 0]
  - name: back_left
    position: [1.70, 0.20, 0.80]
    rpy: [3.14159265, 0, 1.5707963]
  - name: back_right
    position: [1.70, -0.20, 0.85]
    rpy: [3.14159265, 0, -1.5707963]
