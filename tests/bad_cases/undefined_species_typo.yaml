# A reference to an undefined species, with a suggestion for the typo 'glas'.
# expect: undefined_species_typo.yaml:15:31: error: 'species' refers to undefined species 'glas'; did you mean 'glass'? (defined species: 'glass', 'steel')
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}
  - {name: steel, density: 7800 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glas, position: [0.005, 0.005, 0.005], radius: 1 mm}
