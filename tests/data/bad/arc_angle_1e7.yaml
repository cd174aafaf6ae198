# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: an arc of 1e7 rad (1.6 million turns).
paths:
  - name: p
    start: {position: [1.0, 0, 0], rpy: [0, 0, 0]}
    segments:
      - arc: {centre: [0, 0, 0], angle: 1e7}
