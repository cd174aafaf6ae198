# Found by fuzz_acm: a pair written as a map with a key but no value.
robot: planar_2r
disabled:
  - [base_link, link1, Adjacent]
  - {link1: base_link, link1, Adjacenton: Never}
