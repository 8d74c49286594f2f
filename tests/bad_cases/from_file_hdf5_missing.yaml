# from_file naming an HDF5 output that does not exist (the fill has not been run): refused at the key 'file'.
# expect: from_file_hdf5_missing.yaml:11:29: error: the file 'no_such_fill_output/particles.h5' does not exist: has the run that writes it (its 'hdf5' output) been made?
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: from_file, file: no_such_fill_output/particles.h5}
