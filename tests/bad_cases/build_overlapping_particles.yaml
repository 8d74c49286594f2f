# A build-time error: two single-particle insertions overlap (centres 1 mm apart, radii 1 mm).
# expect: build_overlapping_particles.yaml:15:5: error: particles overlap at the start:
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
  - {type: particle, species: glass, position: [0.006, 0.005, 0.005], radius: 1 mm}
