# Issue 10.2: a lattice of ~6e10 sites allocated gigabytes, then died of std::bad_alloc without a location.
# The resource guard refuses it at its 'spacing' before anything is allocated.
# expect: resource_lattice_too_many_sites.yaml:12:46: error: this insertion (lattice sites) would create 6.4e+10 particles, more than dpmapp handles in one run (1e+09)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: lattice, species: glass, spacing: 1e-5 m, radius: 1e-6 m, region: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}}
