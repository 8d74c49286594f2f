# A particle table without its 'radius' column (from_file_missing_radius.csv, beside this case): refused at
# build time, naming the table and its line.
# expect: from_file_missing_radius.yaml:12:29: error: 'from_file_missing_radius.csv' line 1: the header has no column 'radius' (needed: x, y, z, radius; optional: vx, vy, vz, wx, wy, wz, species)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: from_file, file: from_file_missing_radius.csv}
