# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a path step of 1e-9 m (5e8 samples, unbounded work before).
paths:
  - name: p
    step: 1e-9
    start: {position: [0.5, 0, 0], rpy: [0, 0, 0]}
    segments:
      - line: {to: [1.0, 0, 0]}
