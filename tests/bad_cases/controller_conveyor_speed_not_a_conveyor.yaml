# A conveyor_speed actuator drives a conveyor's belt: naming a motion of another type is refused, with its type.
# expect: controller_conveyor_speed_not_a_conveyor.yaml:23:47: error: motions[0] is a 'fixed' motion, not a conveyor: only a conveyor has a belt speed to set
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: base, density: 2500 kg/m^3}
  - {name: belt, density: 2500 kg/m^3}
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: base, radius: 1 mm, position: [0.002, 0.005, 0.001]}
  - {type: particle, species: belt, radius: 1 mm, position: [0.008, 0.005, 0.001]}
  - {type: particle, species: glass, radius: 1 mm, position: [0.005, 0.005, 0.004]}
motions:
  - {type: fixed, species: base}
  - {type: conveyor, species: belt, direction: [1, 0, 0], speed: 0.01 m/s}
measurements:
  - {name: vx, type: mean_velocity, component: x}
controllers:
  - {name: belt, measurement: vx, target: "0.01", integral: 1,
     actuator: {type: conveyor_speed, motion: 0}}
