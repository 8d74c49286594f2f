# A servo lid on an FCC packing of 72 beads (3 x 3 cells, periodic in x and y, 2 cells high, no gravity): the lid
# starts touching the top layer and a PI controller moves it until the beads push it with 0.01 N (139 Pa).
# tests/integration/test_controller.cpp.
simulation:
  end_time: 0.2 s
  domain: {min: [0, 0, 0], max: [8.485281374239 mm, 8.485281374239 mm, 0.02]}
  gravity: [0, 0, 0]
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
species:
  - {name: glass, density: 2500}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000, damping: 0.01}
    tangential: {type: linear_coulomb, stiffness: 300, friction: 0.3}
particles:
  - {type: lattice, species: glass, arrangement: fcc, spacing: 2 mm, radius: 1 mm, region: {min: [0, 0, 0.292893218813 mm], max: [8.485281374239 mm, 8.485281374239 mm, 5.949747468306 mm]}}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: plane, species: glass, point: [0, 0, 6.242640687119 mm], normal: [0, 0, -1]}
measurements:
  - {name: lid, type: wall_force, wall: 1, component: z}
  - {name: floor, type: wall_force, wall: 0, component: z}
controllers:
  - name: servo
    measurement: lid
    target: "0.01"
    proportional: -2e-2
    integral: -0.6
    limits: [-0.05, 0.05]
    actuator: {type: wall_velocity, wall: 1, direction: [0, 0, 1]}
