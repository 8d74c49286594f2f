# A build-time error: the given time step is far above t_c/10 for the stiffness of the contact law.
# expect: build_time_step_too_large.yaml:5:14: error: time step 0.001 s is too large for the stiffest contact (glass-glass, contact duration t_c = 
simulation:
  end_time: 0.01 s
  time_step: 1 ms
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
