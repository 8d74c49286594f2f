# The same species pair has two contact laws.
# expect: contact_law_pair_given_twice.yaml:13:14: error: the contact law for (glass, glass) is given twice (first at line 11)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - species: [glass, glass]
    normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
  - species: [glass, glass]
    normal: {type: linear_spring_dashpot, stiffness: 2000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
