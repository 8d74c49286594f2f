# The source file (from_file_source.h5, a run with species glass and steel) has particles of a species this
# case does not declare: refused at 'file', naming the species with a did-you-mean.
# expect: from_file_unknown_species.yaml:13:29: error: 'from_file_source.h5' has particles of species 'steel', which this case does not declare; did you mean 'steal'? (species are matched by name; this case has 'glass', 'steal')
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: glass, density: 2500 kg/m^3}
  - {name: steal, density: 7800 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: from_file, file: from_file_source.h5}
