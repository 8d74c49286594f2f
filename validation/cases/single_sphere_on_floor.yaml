# One glass sphere (r = 1 mm) on a floor, for single-particle checks (bouncing, incline, rolling
# resistance): the checks vary gravity, the initial state and the contact law.
simulation:
  end_time: 0.2
  domain: {min: [-0.5, -0.5, -0.01], max: [0.5, 0.5, 0.2]}
  gravity: [0, 0, -9.81]
species:
  - {name: glass, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-4}
    tangential: {type: linear_coulomb, stiffness: 3100, friction: 0.5}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [0, 0, 1 mm], velocity: [0, 0, 0]}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
outputs:
  - {type: particle_trace, every_steps: 10}
