# An event's set_parameter names a parameter the case does not declare (a typo): refused when the case is
# checked, with the declared name that is closest.
# expect: event_set_parameter_unknown_name.yaml:18:56: error: no parameter is named 'omgea'; did you mean 'omega'?
simulation:
  end_time: 0.01 s
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
parameters:
  - {name: omega, value: 0}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0, 0, 0], radius: 1 mm}
events:
  - name: spin
    at: 0.005 s
    actions: [{type: set_parameter, value: 6.28, name: omgea}]
