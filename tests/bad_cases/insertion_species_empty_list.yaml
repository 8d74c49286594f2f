# Issue 10.1: an empty species list in an insertion crashed check and run (segmentation fault).
# expect: insertion_species_empty_list.yaml:11:33: error: 'species' in insertion 'random_box' must name at least one species, got an empty list
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: random_box, species: [], count: 10, radius: 1 mm, region: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}}
