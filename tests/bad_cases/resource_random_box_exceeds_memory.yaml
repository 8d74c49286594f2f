# The resource guard: 5e8 particles would need ~477 GiB (1 KiB budgeted per particle), more than any machine
# this suite runs on has; refused at 'count' before anything is allocated.
# expect: resource_random_box_exceeds_memory.yaml:12:47: error: this insertion ('count') would create 5e+08 particles, which need about 476.8 GiB at 1024 B per particle, more than this machine's memory
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [1000, 1000, 1000]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: random_box, species: glass, count: 500000000, radius: 1 mm, region: {min: [0, 0, 0], max: [1000, 1000, 1000]}}
