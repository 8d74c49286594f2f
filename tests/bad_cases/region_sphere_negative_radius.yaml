# A region with a negative radius: the ball an inserter fills must have a radius above zero.
# expect: region_sphere_negative_radius.yaml:17:64: error: 'radius' in region 'sphere' is out of range: -0.005 (m) is not > 0
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: random_box
    species: glass
    count: 10
    region: {type: sphere, centre: [0.02, 0.02, 0.02], radius: -5 mm}
    radius: 1 mm
