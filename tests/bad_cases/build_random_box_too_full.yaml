# Random placement without overlap cannot exceed random close packing (64%): 20,000 spheres of 1 mm fill 131% of a
# 4 cm cube. Refused up front, at 'count', instead of trying count x max_attempts placements first.
# expect: build_random_box_too_full.yaml:12:47: error: 20000 particles of radius at least 0.001 m fill 130.9% of the region, more than random packing reaches (64%); lower 'count' or enlarge the region
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: random_box, species: glass, count: 20000, radius: 1 mm, region: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}}
