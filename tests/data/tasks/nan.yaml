tasks:
  - name: p
    position: [0.5, .nan, 0.0]
    orientation: [0, 0, 0, 1]
