# A unit of the wrong dimension: a length ('2 mm') given for a density.
# expect: unit_wrong_dimension_density.yaml:9:14: error: 'density' in species[0]: the unit of '2 mm' is m, but 'density' expects kg m^-3
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - name: glass
    density: 2 mm

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
