# A unit error: the exponent in 'kg/m^4294967299' overflows; it must be rejected, not wrapped round to kg/m^3.
# expect: unit_exponent_overflow.yaml:10:14: error: 'density' in species[0]: 
# expect: m^4294967299
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - name: glass
    density: 2500 kg/m^4294967299

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
