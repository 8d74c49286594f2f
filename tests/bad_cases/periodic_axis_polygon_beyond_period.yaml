# A bounded wall (a polygon) longer than the period of a periodic axis: walls have no periodic images.
# expect: periodic_axis_polygon_beyond_period.yaml:15:5: error: walls[0] ('polygon') reaches beyond the domain along the periodic axis x (it spans -0.01 to 0.05 m, the period 0 to 0.04 m)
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
  - {type: periodic, axis: x}
walls:
  - {type: polygon, species: glass, corners: [[-0.01, 0, 0], [0.05, 0, 0], [0.05, 0.04, 0], [-0.01, 0.04, 0]]}
  - {type: polygon, species: glass, corners: [[0, 0, 0.04], [0.04, 0, 0.04], [0.04, 0.04, 0.04], [0, 0.04, 0.04]]}
