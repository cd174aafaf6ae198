# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a task that is a number, not a map.
tasks:
  - 5
