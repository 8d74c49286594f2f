# A conveyor needs its speed (and its direction): the schema and dpmapp both name the missing key.
# expect: conveyor_without_speed.yaml:14:5: error: missing required key 'speed' in motion 'conveyor' (the belt's speed along 'direction', may depend on t)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: base, density: 2500 kg/m^3}
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [0.005, 0.005, 0.004]}
motions:
  - {type: conveyor, species: base, direction: [1, 0, 0]}
