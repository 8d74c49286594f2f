# A wrong type: text where a number is expected ('end_time: soon').
# expect: wrong_type_text_for_number.yaml:4:13: error: 'end_time' in 'simulation': expected a number, got 'soon'
simulation:
  end_time: soon
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
