# A cylinder region whose inner radius is above its outer one: no point could be inside.
# expect: region_cylinder_r_min_above_r_max.yaml:13:21: error: 'r_min' (0.03 m) of a cylinder region must be below 'r_max' (0.02 m)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
boundaries:
  - type: delete_box
    region: {type: cylinder, point: [0.02, 0.02, 0], axis: [0, 0, 1],
             r_min: 30 mm, r_max: 20 mm, axial_min: 0, axial_max: 0.01}
