# The scene behind the checkpoint fuzzer's seeds (scripts/fuzz.sh runs it to make them) and the scene
# fuzz_checkpoint_reader.cpp restores every input into: small, with every kind of state a checkpoint holds
# (contact history with friction and rolling springs, moving walls, run-time insertion and removal, a
# periodic axis, VTK/CSV/HDF5 output states).
simulation:
  name: checkpoint_seed
  end_time: 3 ms
  time_step: 1e-5 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.02]}
  gravity: [1, 0, -9.81]
  seed: 3
species:
  - {name: g, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 250 N/m, damping: 1e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 75 N/m, friction: 0.5}
    rolling: {type: spring_dashpot_slider, stiffness: 25 N/m, friction: 0.1}
particles:
  - {type: random_box, species: g, count: 30, radius: 0.7 mm, region: {min: [0, 0, 0.001], max: [0.01, 0.01, 0.006]}}
  - {type: rate_box, species: g, radius: 0.7 mm, region: {min: [0, 0, 0.01], max: [0.01, 0.01, 0.015]}, rate: 5000}
walls:
  - {type: plane, species: g, point: [0, 0, 0], normal: [0, 0, 1], velocity: ["0.05*sin(60*t)", 0, 0]}
boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: delete_box, region: {min: [0, 0, 0.018], max: [0.01, 0.01, 0.02]}}
outputs:
  - {type: vtk, every_steps: 100}
  - {type: energy_series, every_steps: 50}
checkpoint:
  every_steps: 50
  keep: 10
