# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: objects is a map, not a list; the entry is a scalar.
objects: 5
