# Two independent build-time errors: a time step too large for the stiffness, and two overlapping particles.
# Both must be reported in the same pass.
# expect: many_build_errors_time_step_and_overlap.yaml:7:14: error: time step 0.001 s is too large for the stiffest contact (glass-glass
# expect: many_build_errors_time_step_and_overlap.yaml:18:5: error: particles overlap at the start:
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
  - {type: particle, species: glass, position: [0.006, 0.005, 0.005], radius: 1 mm}
