# An insertion region reaching outside the domain would place particles outside it.
# expect: lattice_region_outside_domain.yaml:11:66: error: the region [0, 0, 0] to [0.04, 0.04, 0.08] m reaches outside the domain [0, 0, 0] to [0.04, 0.04, 0.04] m: particles must start inside the domain; shrink the region or enlarge 'simulation.domain'
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: lattice, species: glass, spacing: 4 mm, radius: 1 mm, region: {min: [0, 0, 0], max: [0.04, 0.04, 0.08]}}
