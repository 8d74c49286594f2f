# A Cartesian grid corner (min) with cylindrical coordinates, which take r_range, theta_range, z_range.
# expect: cg_cylindrical_with_min.yaml:22:10: error: 'min' is a corner of a Cartesian grid; with coordinates: cylindrical give r_range, theta_range and z_range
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
    coordinates: cylindrical
    axis: {point: [0.005, 0.005, 0], direction: [0, 0, 1]}
    average: theta
    points: [10, 10]
    min: [0, 0, 0]
    width: 1 mm
