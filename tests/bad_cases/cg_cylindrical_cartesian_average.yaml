# A Cartesian average (xy) with cylindrical coordinates.
# expect: cg_cylindrical_cartesian_average.yaml:20:14: error: average: xy is for cartesian coordinates; cylindrical ones average over none, z, theta, theta_z, r_theta or r_theta_z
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
    average: xy
    points: [10]
    width: 1 mm
