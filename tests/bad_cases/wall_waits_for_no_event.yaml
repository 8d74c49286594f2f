# A wall that waits for an event to start moving needs an event that starts it: without one it never moves.
# expect: wall_waits_for_no_event.yaml:13:90: error: walls[0] waits for an event to start its motion, but no event has a start_wall_motion action for it
simulation:
  end_time: 0.01 s
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0, 0, 0], radius: 1 mm}
walls:
  - {type: plane, species: glass, point: [0, 0, -0.5], normal: [0, 0, 1], motion_starts: by_event, velocity: [0, 0, 0.1]}
