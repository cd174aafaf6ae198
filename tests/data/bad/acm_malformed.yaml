# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: not YAML at all.
disabled: [a, b
