# A CSV output's file must be a plain name: a hidden name could be taken for one of dpmapp's temporaries.
# expect: output_file_hidden_name.yaml:13:33: error: 'file' must be a plain file name inside the run folder (no '/', no '..', not starting with '.'), got '.energy.csv'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0.02, 0.02, 0.02], radius: 1 mm}
outputs:
  - {type: energy_series, file: .energy.csv}
