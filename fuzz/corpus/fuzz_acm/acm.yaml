robot: planar_3r
links: 5
analysis: {samples: 1000, seed: 1}
disabled:
  - [base_link, link1, Adjacent]
  - [link1, link2, Adjacent]
  - {link1: link2, link2: link3, reason: Never}
