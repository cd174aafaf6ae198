# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: an object 1e300 m away.
objects:
  - name: far
    type: sphere
    radius: 0.1
    pose: {position: [1e300, 0, 0]}
