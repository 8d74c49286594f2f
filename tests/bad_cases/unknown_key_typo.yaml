# An unknown key with a close match: 'stifness' for 'stiffness' in a contact-law slot.
# expect: unknown_key_typo.yaml:13:7: error: unknown key 'stifness' in normal_force 'linear_spring_dashpot'; did you mean 'stiffness'?
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal:
      type: linear_spring_dashpot
      stifness: 1000 N/m

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
