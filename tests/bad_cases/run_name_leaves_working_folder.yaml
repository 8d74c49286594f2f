# Issue 10.7: a run name with '..' made the run folder outside the working folder.
# expect: run_name_leaves_working_folder.yaml:4:9: error: 'name' must be a plain name (no '/', no '..', not starting with '.'), got '../../escape'
simulation:
  name: ../../escape
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0.02, 0.02, 0.02], radius: 1 mm}
