# Two resolved directions (average: z) but one point count.
# expect: cg_points_count_mismatch.yaml:19:13: error: 'points' has 1 counts, and average: z leaves 2 direction(s) resolved: give one count per resolved directio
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
  - type: cg
    average: z
    points: [10]
    width: 1 mm
