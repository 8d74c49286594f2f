# A YAML syntax error: the flow list of 'max' is never closed.
# expect: yaml_syntax_unclosed_bracket.yaml:5:50: error: YAML syntax error: illegal flow end
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
