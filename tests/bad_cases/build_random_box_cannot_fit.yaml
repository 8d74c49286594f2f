# A build-time error: 110 particles of radius 1 mm (46% of a 1 cm cube) pass the volume check, but random placement jams near 38%.
# expect: build_random_box_cannot_fit.yaml:15:5: error: could place only 
# expect: of 110 particles without overlap after 200 attempts each; enlarge the region, lower 'count' or raise 'max_attempts'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: random_box
    species: glass
    count: 110
    radius: 1 mm
    region: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
    max_attempts: 200
