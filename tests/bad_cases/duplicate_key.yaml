# A duplicate key: 'density' is given twice in the same species map.
# expect: duplicate_key.yaml:10:5: error: duplicate key 'density' in species[0] (first given at 9:5)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - name: glass
    density: 2500 kg/m^3
    density: 7800 kg/m^3

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
