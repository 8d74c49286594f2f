# Several independent errors in one file: all of them must be reported together, in one pass.
# expect: many_errors_reported_together.yaml:10:13: error: 'end_time' in 'simulation' is out of range: -1 (s) is not > 0
# expect: many_errors_reported_together.yaml:12:12: error: 'gravity' in 'simulation' must have 3 components, got 2
# expect: many_errors_reported_together.yaml:15:41: error: unknown key 'colour' in species[0]; valid keys: 'name', 'density'
# expect: many_errors_reported_together.yaml:18:43: error: unknown key 'stifness' in normal_force 'linear_spring_dashpot'; did you mean 'stiffness'?
# expect: many_errors_reported_together.yaml:21:78: error: 'radius' in insertion 'particle': the unit of '2 kg' is kg, but 'radius' expects m
# expect: many_errors_reported_together.yaml:24:12: error: unknown wall type 'plan'; did you mean 'plane'? (valid wall types: 'axisymmetric', 'cylinder', 'intersection', 'mesh', 'plane', 'polygon')
# expect: many_errors_reported_together.yaml:21:31: error: 'species' refers to undefined species 'glas'; did you mean 'glass'? (defined species: 'glass')
simulation:
  end_time: -1 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
  gravity: [0, 0]

species:
  - {name: glass, density: 2500 kg/m^3, colour: green}

contact_laws:
  - normal: {type: linear_spring_dashpot, stifness: 1000 N/m}

particles:
  - {type: particle, species: glas, position: [0.005, 0.005, 0.005], radius: 2 kg}

walls:
  - {type: plan, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
