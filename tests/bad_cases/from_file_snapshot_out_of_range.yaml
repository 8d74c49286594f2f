# A snapshot index beyond those of the source file, refused at 'snapshot'. from_file_source.h5 beside this case
# has 3 snapshots (t = 0, 1 and 2 ms): the hdf5 output (interval: 1 ms, contacts: false) of a 2 ms run of two
# resting beads, one glass at (3, 5, 5) mm and one steel at (7, 5, 5) mm, in this case's domain and species.
# expect: from_file_snapshot_out_of_range.yaml:15:60: error: snapshot 9 is not in 'from_file_source.h5': it has 3 snapshots (0 to 2, or -1 to -3 from the last)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: glass, density: 2500 kg/m^3}
  - {name: steel, density: 7800 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  # the source's last snapshot is taken without 'snapshot'
  - {type: from_file, file: from_file_source.h5, snapshot: 9}
