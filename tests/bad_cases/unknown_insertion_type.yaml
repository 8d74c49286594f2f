# An unknown component type with no close match: insertion type 'pour' lists the valid insertion types.
# expect: unknown_insertion_type.yaml:14:11: error: unknown insertion type 'pour' (valid insertion types: 'from_file', 'lattice', 'particle', 'random_box', 'rate_box', 'rough_base')
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: pour
    species: glass
    radius: 1 mm
