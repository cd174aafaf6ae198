# A post beside the tasks of ur5_tasks.yaml, drawn in the `place --plot` end-to-end test.
objects:
  - name: post
    type: cylinder
    radius: 0.05
    length: 0.4
    frame: world
    pose:
      position: [0.45, -0.6, 0.2]
      orientation: [0, 0, 0, 1]
