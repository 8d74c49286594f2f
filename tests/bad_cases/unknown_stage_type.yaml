# An unknown stage type in the stages list: 'final_states' for 'final_state'.
# expect: unknown_stage_type.yaml:18:11: error: unknown stage type 'final_states'; did you mean 'final_state'? (valid stage types: 'cg', 'final_state')
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

stages:
  - type: final_state
  - type: final_states
