# SPDX-License-Identifier: BSD-3-Clause
# Hostile input: a disabled pair that names a link that does not exist.
disabled:
  - [base_link, nowhere, Never]
