# Glass beads poured into a box with a floor: 1,000 polydisperse spheres placed at random without
# overlap, settling under gravity onto a frictional floor inside four side walls.
simulation:
  name: settling
  end_time: 0.15 s
  domain: {min: [0, 0, 0], max: [0.03, 0.03, 0.06]}
  gravity: [0, 0, -9.81]
  seed: 7

species:
  - name: glass
    density: 2500 kg/m^3
  - name: steel
    density: 7800 kg/m^3

contact_laws:
  - species: [glass, glass]
    normal: {type: linear_spring_dashpot, stiffness: 1000 N/m, damping: 2e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 285.7 N/m, friction: 0.5}
  - species: [glass, steel]
    normal: {type: linear_spring_dashpot, stiffness: 1000 N/m, damping: 2e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 285.7 N/m, friction: 0.4}

particles:
  - type: random_box
    species: glass
    count: 1000
    radius: {type: uniform, min: 0.8 mm, max: 1.2 mm}
    region: {min: [0, 0, 0.002], max: [0.03, 0.03, 0.05]}

walls:
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: plane, species: steel, point: [0, 0, 0], normal: [1, 0, 0]}
  - {type: plane, species: steel, point: [0.03, 0, 0], normal: [-1, 0, 0]}
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 1, 0]}
  - {type: plane, species: steel, point: [0, 0.03, 0], normal: [0, -1, 0]}

outputs:
  - type: vtk
    interval: 0.005 s

stages:
  - type: final_state
