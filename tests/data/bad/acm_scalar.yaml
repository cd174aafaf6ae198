# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: disabled is a scalar.
disabled: 7
