# Bidisperse glass beads (radius 0.25 mm and 5 mm: size ratio 1:20) poured into a conical hopper (an STL
# mesh, made by make_hopper_stl.py) inside a cylinder, flowing out through the outlet into an outflow box.
# The contact law is given by restitution and contact duration, so every pair of sizes has the same t_c.
simulation:
  end_time: 0.2
  gravity: [0, 0, -9.81]
  domain: {min: [-0.045, -0.045, -0.04], max: [0.045, 0.045, 0.09]}
species:
  - {name: glass, density: 2500}
  - {name: steel, density: 7800}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.5, contact_duration: 1e-4}
    tangential: {type: linear_coulomb, stiffness: 50, friction: 0.3}
particles:
  - {type: rate_box, species: glass, radius: 0.25 mm, rate: 20000, stop: 0.1,
     region: {min: [-0.025, -0.025, 0.05], max: [0.025, 0.025, 0.085]}}
  - {type: rate_box, species: glass, radius: 5 mm, rate: 100, stop: 0.1,
     region: {min: [-0.025, -0.025, 0.05], max: [0.025, 0.025, 0.085]}}
walls:
  - {type: mesh, species: steel, file: hopper.stl, scale: 0.001}
  - {type: cylinder, species: steel, point: [0, 0, 0], axis: [0, 0, 1], radius: 0.04}
boundaries:
  - {type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, -0.03]}}
outputs:
  - {type: energy_series, every_steps: 1000}
stages:
  - {type: final_state}
