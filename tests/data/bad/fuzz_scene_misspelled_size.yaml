# Found by fuzz_scene: a box whose 'size' key is misspelled.
objects:
  - name: table
    type: box
    syze: [1.0, 0.6, 0.05]
    pose: {position: [0.5, 0, -0.03], rpy: [0, 0, 0.3]}
