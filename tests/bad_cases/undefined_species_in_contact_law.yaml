# A reference to an undefined species in a contact law's species pair: 'stel' for 'steel'.
# expect: undefined_species_in_contact_law.yaml:12:22: error: 'species' refers to undefined species 'stel'; did you mean 'steel'? (defined species: 'glass', 'steel')
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}
  - {name: steel, density: 7800 kg/m^3}

contact_laws:
  - species: [glass, stel]
    normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
