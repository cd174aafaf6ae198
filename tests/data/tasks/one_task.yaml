# SPDX-License-Identifier: BSD-3-Clause
# One reachable task pose of the UR5-sized test arm, in the world frame.
tasks:
  - name: a
    position: [0.4, 0.2, 0.3]
    orientation: [1, 0, 0, 0]
