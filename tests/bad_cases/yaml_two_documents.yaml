# A YAML file holding two documents: the second one (with the walls) must not be silently ignored.
# expect: yaml_two_documents.yaml:16:1: error: 
# expect: document
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}
---
walls:
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 0, 1]}
