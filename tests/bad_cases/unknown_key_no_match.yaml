# An unknown key with no close match: the message lists the valid keys of a species.
# expect: unknown_key_no_match.yaml:10:5: error: unknown key 'colour' in species[0]; valid keys: 'name', 'density'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - name: glass
    density: 2500 kg/m^3
    colour: green

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
