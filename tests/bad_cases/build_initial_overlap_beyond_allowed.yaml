# Initial overlaps are accepted up to 10% of the smaller radius; these two beads overlap by 15%: still refused,
# naming both particles, their insertions' lines and the overlap.
# expect: build_initial_overlap_beyond_allowed.yaml:14:5: error: particles overlap at the start: particle 0 (from particles[0] at line 13) and particle 1 (from particles[1] at line 14) overlap by 0.00015 m (15% of the smaller radius, above simulation.initial_overlap.allow = 10%)
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
  initial_overlap: {allow: 0.1}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0.004, 0.005, 0.005], radius: 1 mm}
  - {type: particle, species: glass, position: [0.00585, 0.005, 0.005], radius: 1 mm}
