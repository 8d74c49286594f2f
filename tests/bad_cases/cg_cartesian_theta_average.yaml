# A cylindrical average (theta) with Cartesian coordinates (the default).
# expect: cg_cartesian_theta_average.yaml:18:14: error: average: theta is for coordinates: cylindrical; cartesian coordinates average over none, x, y, z, xy, xz, yz or xyz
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
    average: theta
    points: [10, 10]
    width: 1 mm
