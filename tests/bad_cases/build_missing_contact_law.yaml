# A build-time error: glass particles can touch the steel floor, but no law covers (glass, steel).
# expect: build_missing_contact_law.yaml:12:5: error: no contact law for species (glass, steel), which can touch
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}
  - {name: steel, density: 7800 kg/m^3}

contact_laws:
  - species: [glass, glass]
    normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

walls:
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 0, 1]}
