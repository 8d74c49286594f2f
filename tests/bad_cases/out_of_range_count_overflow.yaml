# A value out of range: a count too large for an integer (it must not be silently clamped).
# expect: out_of_range_count_overflow.yaml:16:12: error: 'count' in insertion 'random_box' is out of range: 99999999999999999999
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
    count: 99999999999999999999
    radius: 0.5 mm
    region: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
