# The domain is periodic along x and the cylinder's axis is along z: a periodic face would cut its rings.
# expect: cg_cylindrical_axis_across_periodic.yaml:19:49: error: the domain is periodic along x, and the axis (0, 0, 1) is not: cylindrical coordinates need the axis along the peri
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
    width: 1 mm

boundaries:
  - {type: periodic, axis: x}
