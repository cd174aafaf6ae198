# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a path step of 1e-300 m (undefined conversion to a count before).
paths:
  - name: p
    step: 1e-300
    start: {position: [0.5, 0, 0], rpy: [0, 0, 0]}
    segments:
      - line: {to: [1.0, 0, 0]}
