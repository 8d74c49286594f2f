# Issue 10.5: a particle outside the domain (z = 0.5 m, domain up to 0.04 m) was accepted.
# expect: particle_outside_domain.yaml:11:48: error: the particle's centre [0.02, 0.02, 0.5] m lies outside the domain [0, 0, 0] to [0.04, 0.04, 0.04] m; move it or enlarge 'simulation.domain'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0.02, 0.02, 0.5], radius: 1 mm}
