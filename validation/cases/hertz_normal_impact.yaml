# Chung & Ooi (2011) test 1: two identical glass spheres, R = 10 mm, each at 10 m/s towards the other,
# elastic Hertz contact (E = 48 GPa, nu = 0.20, rho = 2800 kg/m^3). The check varies it for limestone,
# for test 2 (sphere on a rigid wall) and for test 3 (restitution sweep).
simulation:
  end_time: 6e-5
  time_step: 8e-8            # about t_c / 500
  domain: {min: [-0.05, -0.05, -0.05], max: [0.05, 0.05, 0.05]}
species:
  - {name: glass, density: 2800, youngs_modulus: 48 GPa, poisson_ratio: 0.20}
contact_laws:
  - normal: {type: hertz, restitution: 1, design_speed: 20}
particles:
  - {type: particle, species: glass, radius: 10 mm, position: [-10.0001 mm, 0, 0], velocity: [10, 0, 0]}
  - {type: particle, species: glass, radius: 10 mm, position: [10.0001 mm, 0, 0], velocity: [-10, 0, 0]}
outputs:
  - {type: particle_trace, every_steps: 1}
