# A build-time error: a particle starts in a wall (a floor at z = 5 mm through a bead at z = 5.5 mm, radius 1 mm).
# Items are numbered 0-based, as in the outputs: the third insertion is particles[2], the second wall walls[1].
# expect: build_particle_overlaps_wall.yaml:17:5: error: particles overlap at the start: particle 2 (from particles[2] at line 17) and walls[1] (line 21) overlap by
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.002, 0.002, 0.008], radius: 1 mm}
  - {type: particle, species: glass, position: [0.008, 0.008, 0.008], radius: 1 mm}
  - {type: particle, species: glass, position: [0.005, 0.005, 0.0055], radius: 1 mm}

walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: plane, species: glass, point: [0, 0, 0.005], normal: [0, 0, 1]}
