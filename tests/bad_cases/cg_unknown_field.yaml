# A misspelt field name (did-you-mean).
# expect: cg_unknown_field.yaml:20:23: error: 'fields' in stage 'cg': unknown choice 'velocty'; did you mean 'velocity'? (choices: 'number_density', 'volume_fra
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
    fields: [density, velocty]
    width: 1 mm
