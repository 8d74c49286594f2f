# A wrong type: a map where a number is expected ('density').
# expect: wrong_type_map_for_number.yaml:9:5: error: 'density' in species[0] must be a number, got a map
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - name: glass
    density: {value: 2500, unit: kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
