# The coarse-graining grid reaches above the domain (z up to 0.02 m in a domain 0.01 m high).
# expect: cg_grid_outside_domain.yaml:18:10: error: the grid does not fit the domain along z: [0, 0.02] m against the domain's [0, 0.01] m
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
    max: [0.01, 0.01, 0.02]
    average: xy
    points: [10]
    width: 1 mm
