# An unknown key with a close match deep in the tree: 'mx' for 'max' in the region of a random_box insertion.
# expect: unknown_key_typo_nested.yaml:20:7: error: unknown key 'mx' in 'region' of insertion 'random_box'; did you mean 'max'?
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: random_box
    species: glass
    count: 10
    radius: 0.5 mm
    region:
      min: [0, 0, 0]
      mx: [0.01, 0.01, 0.01]
