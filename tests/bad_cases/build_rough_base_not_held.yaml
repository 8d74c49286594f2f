# A rough base is generated, not settled: its species must be held, or the bed would collapse under the flow.
# expect: build_rough_base_not_held.yaml:12:33: error: the rough_base's species 'base' is not held: add it to 'motions', e.g. motions: [{type: fixed, species: base}]
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: base, density: 2500 kg/m^3}
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: rough_base, species: base, radius: 0.5 mm, surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}}
  - {type: particle, species: glass, radius: 1 mm, position: [0.005, 0.005, 0.004]}
