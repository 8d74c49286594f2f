# Homogeneous cooling of a granular gas (Haff's law): 2,000 frictionless spheres, d = 1 mm, solid fraction
# 0.1, in a fully periodic cube of side 21.88 mm, velocity components uniform in [-1, 1] m/s, e = 0.9.
# The contact duration (1e-5 s) is 1% of the initial mean free time (Haff assumes instantaneous collisions).
simulation:
  end_time: 0.06
  domain: {min: [0, 0, 0], max: [21.88 mm, 21.88 mm, 21.88 mm]}
  seed: 3
species:
  - {name: grain, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, restitution: 0.9, contact_duration: 1e-5}
particles:
  - {type: random_box, species: grain, count: 2000, radius: 0.5 mm, random_velocity: 1.0,
     region: {min: [0, 0, 0], max: [21.88 mm, 21.88 mm, 21.88 mm]}}
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}
outputs:
  - {type: energy_series, every_steps: 100}
