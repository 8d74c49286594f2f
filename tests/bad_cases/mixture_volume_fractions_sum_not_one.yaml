# Volume fractions of a mixture that add up to 0.7: by volume they are shares of the solid, which must add up to 1.
# expect: mixture_volume_fractions_sum_not_one.yaml:20:16: error: 'fractions' by volume must add up to 1 (within 1e-09), got 0.7
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}

species:
  - {name: small, density: 2500 kg/m^3}
  - {name: large, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - type: lattice
    species: [small, large]
    radii: [1 mm, 1.5 mm]
    spacing: 4 mm
    fractions_by: volume
    fractions: [0.3, 0.4]
    region: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
