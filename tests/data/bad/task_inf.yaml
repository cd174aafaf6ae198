# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a task position that is not finite.
tasks:
  - position: [.4, .inf, .3]
    orientation: [0, 0, 0, 1]
