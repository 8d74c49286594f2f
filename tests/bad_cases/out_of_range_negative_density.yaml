# A value out of range: a negative density.
# expect: out_of_range_negative_density.yaml:9:14: error: 'density' in species[0] is out of range: -2500 (kg m^-3) is not > 0
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - name: glass
    density: -2500 kg/m^3

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
