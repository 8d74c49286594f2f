# A front's bins need a positive width: the schema and dpmapp both name the key.
# expect: measurement_front_bin_width_zero.yaml:13:79: error: 'bin_width' in measurement 'front_position' is out of range: 0 (m) is not > 0
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [0.005, 0.005, 0.004]}
measurements:
  - {name: front, type: front_position, component: z, bin_axis: x, bin_width: 0}
