# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a box of NaN size.
objects:
  - name: crate
    type: box
    size: [.nan, 0.2, 0.2]
