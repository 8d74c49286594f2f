# Several independent build-time errors in one file: all must be reported together, not one per attempt.
# expect: many_build_errors_reported_together.yaml:28:61: error: 'normal' of a plane must not be zero
# expect: many_build_errors_reported_together.yaml:19:14: error: lattice spacing 0.0015 m is smaller than the largest particle diameter 0.002 m: the particles would overlap
# expect: many_build_errors_reported_together.yaml:25:35: error: 'max' of 'region' must be above 'min' in every axis
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: lattice
    species: glass
    radius: 1 mm
    spacing: 1.5 mm
    region: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
  - type: random_box
    species: glass
    count: 1
    radius: 0.5 mm
    region: {min: [0, 0, 0], max: [0.01, 0.01, 0]}

walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 0]}
