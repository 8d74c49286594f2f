# A duplicate key inside a flow map: 'stiffness' twice in the normal slot.
# expect: duplicate_key_flow_map.yaml:11:64: error: duplicate key 'stiffness' in normal_force 'linear_spring_dashpot' (first given at 11:43)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m, stiffness: 2000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
