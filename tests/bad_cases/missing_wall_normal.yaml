# A missing required key in a component: the plane wall has no 'normal'.
# expect: missing_wall_normal.yaml:17:5: error: missing required key 'normal' in wall 'plane'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

walls:
  - type: plane
    species: glass
    point: [0, 0, 0]
