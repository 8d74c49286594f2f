# A small scene that exercises everything a checkpoint must carry: frictional contacts with rolling
# resistance (contact history), a periodic axis with gravity along it (wrapping), a conveyor floor and a
# descending lid (moving walls with state), insertion during the run from two species (insertion state,
# random stream), an outflow box (removal), and the energy audit (its totals). Used by tests/cli/test_restart.py.
simulation:
  name: restart_mix
  end_time: 0.06 s
  time_step: 1e-5 s
  domain: {min: [0, 0, 0], max: [0.02, 0.012, 0.03]}
  gravity: [1.5, 0, -9.81]
  seed: 11

species:
  - name: a
    density: 2500 kg/m^3
  - name: b
    density: 1200 kg/m^3
  - name: wall
    density: 7800 kg/m^3

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 250 N/m, damping: 1e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 75 N/m, friction: 0.5}
    rolling: {type: spring_dashpot_slider, stiffness: 25 N/m, friction: 0.1}

particles:
  - type: random_box
    species: a
    count: 120
    radius: {type: uniform, min: 0.7 mm, max: 0.9 mm}
    region: {min: [0, 0, 0.001], max: [0.02, 0.012, 0.012]}
    random_velocity: 0.05 m/s
  - type: rate_box
    species: [a, b]
    fractions: [1, 2]
    radius: {type: normal, mean: 0.75 mm, std: 0.05 mm}
    region: {min: [0, 0, 0.014], max: [0.02, 0.012, 0.02]}
    rate: 4000*(1 + sin(100*t))
    random_velocity: 0.1 m/s

walls:
  - {type: plane, species: wall, point: [0, 0, 0], normal: [0, 0, 1], velocity: ["0.05*sin(60*t)", 0, 0]}
  - {type: plane, species: wall, point: [0, 0, 0], normal: [0, 1, 0]}
  - {type: plane, species: wall, point: [0, 0.012, 0], normal: [0, -1, 0]}
  - {type: plane, species: wall, point: [0, 0, 0.028], normal: [0, 0, -1], velocity: [0, 0, -0.05]}

boundaries:
  - {type: periodic, axis: x}
  - {type: delete_box, region: {min: [0.018, 0, 0], max: [0.02, 0.003, 0.004]}}

outputs:
  - {type: vtk, every_steps: 500}
  - {type: energy_series, every_steps: 100}
  - {type: energy_balance, every_steps: 100}

checkpoint:
  every_steps: 1000
  keep: 3
