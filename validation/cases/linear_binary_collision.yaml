# Two equal spheres (m = 1 kg each) in a head-on collision under the linear spring-dashpot law with the
# example of validation/REFERENCES.md section 1: k = 2e5 N/m, gamma = 25 kg/s, so m* = 0.5 kg,
# t_c = 4.9712e-3 s and e = 0.88313. No clipping of attractive forces at the end of the contact.
simulation:
  end_time: 0.01
  time_step: 2.4856e-5          # t_c / 200
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
species:
  - {name: unit, density: 238.73241463784300}   # m = 1 kg for r = 0.1 m
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 2e5, damping: 25}
particles:
  - {type: particle, species: unit, radius: 0.1, position: [-0.1005, 0, 0], velocity: [0.5, 0, 0]}
  - {type: particle, species: unit, radius: 0.1, position: [0.1005, 0, 0], velocity: [-0.5, 0, 0]}
outputs:
  - {type: particle_trace, every_steps: 1}
