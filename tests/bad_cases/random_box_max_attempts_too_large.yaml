# Found by fuzz_case_run (fuzz-findings.md, F2): two spheres of 0.1 m cannot fit in a 0.3 m region (their centres
# lie in a 0.1 m cube, at most 0.17 m apart), and with max_attempts 1e12 `dpmapp check` tried for hours.
# expect: random_box_max_attempts_too_large.yaml:12:64: error: 'max_attempts' in insertion 'random_box' is out of range: 1000000000000 is not in [1, 1e+06]
simulation:
  end_time: 1 s
  domain: {min: [0, 0, 0], max: [1, 1, 1]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: random_box, species: glass, count: 2, max_attempts: 1000000000000, radius: 0.1, region: {min: [0, 0, 0], max: [0.3, 0.3, 0.3]}}
