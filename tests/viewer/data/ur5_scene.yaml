# The bench under the tasks of ur5_tasks.yaml.
objects:
  - name: bench
    type: box
    size: [0.4, 0.7, 0.04]
    frame: world
    pose:
      position: [0.6, 0.0, 0.38]
      orientation: [0, 0, 0, 1]
