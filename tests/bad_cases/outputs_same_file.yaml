# Issue 10.4: two outputs writing the same file were accepted; the run interleaved both series in one file.
# expect: outputs_same_file.yaml:14:5: error: outputs[1] ('energy_series') would write 'energy.csv', as outputs[0] ('energy_series') at line 13 does; give one of them another 'file'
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
  - {type: energy_series, file: energy.csv}
  - {type: energy_series, file: energy.csv}
