# The stage names a species the case does not have (did-you-mean).
# expect: cg_unknown_species.yaml:20:15: error: 'species' refers to undefined species 'glas'; did you mean 'glass'? (defined species: 'glass')
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

stages:
  - type: cg
    average: xy
    points: [10]
    species: [glas]
    width: 1 mm
