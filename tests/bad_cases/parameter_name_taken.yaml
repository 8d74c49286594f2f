# A parameter may not take a name that expressions already have (here the time 't').
# expect: parameter_name_taken.yaml:7:12: error: the name 't' is taken by expressions
simulation:
  end_time: 0.01 s
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
parameters:
  - {name: t, value: 1}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0, 0, 0], radius: 1 mm}
