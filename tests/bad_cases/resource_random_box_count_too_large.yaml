# Issue 10.3: a count of 1e12 in a 1000 m box: check and run gave no answer within 20 s.
# expect: resource_random_box_count_too_large.yaml:11:47: error: this insertion ('count') would create 1e+12 particles, more than dpmapp handles in one run (1e+09)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [1000, 1000, 1000]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: random_box, species: glass, count: 1000000000000, radius: 1 mm, region: {min: [0, 0, 0], max: [1000, 1000, 1000]}}
