# A region inside a wall that has no inside (a plane): refused when the case is checked, naming the wall's type.
# expect: region_inside_wall_without_inside.yaml:15:58: error: walls[0] ('plane') has no inside to test points against; inside_wall takes a 'cylinder' or an 'intersection' wall
simulation:
  end_time: 0.01 s
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0, 0, 0.5], radius: 1 mm}
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
boundaries:
  - {type: delete_box, region: {type: inside_wall, wall: 0}}
