# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a frame given as a map.
tasks:
  - position: [0.4, 0.2, 0.3]
    orientation: [0, 0, 0, 1]
    frame: {a: 1}
