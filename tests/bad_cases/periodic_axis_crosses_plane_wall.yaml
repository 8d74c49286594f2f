# Issue 10.6: a plane wall across a periodic axis was accepted; a particle then wrapped round behind it and
# the run failed later with a misleading 'contact is too soft'. A wall parallel to the axis (x-normal) is fine.
# expect: periodic_axis_crosses_plane_wall.yaml:18:5: error: walls[1] ('plane') crosses the periodic axis z: particles leaving through a periodic face would re-enter behind it; make the wall parallel to z or remove the periodic boundary in z
# expect: periodic_axis_crosses_plane_wall.yaml:19:5: error: walls[2] ('cylinder') crosses the periodic axis z
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0.02, 0.02, 0.02], radius: 1 mm}
boundaries:
  - {type: periodic, axis: z}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [1, 0, 0]}
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
  - {type: cylinder, species: glass, point: [0.02, 0.02, 0.02], axis: [1, 0, 0], radius: 0.02 m}
  - {type: cylinder, species: glass, point: [0.02, 0.02, 0.02], axis: [0, 0, 1], radius: 0.02 m}
