# A flat-bottomed, quasi-two-dimensional silo that is filled, settles, and is then opened by an event: the
# orifice plate is a wall that the event 'open' disables once the bed is at rest (its kinetic energy below
# 1e-7 J, checked every 200 steps, and not before 0.1 s). Then the beads drain through a slot 10 mm wide
# (5 d) into a delete_box below, and the measurement 'in_silo' (a count of the beads above the floor) gives the
# discharge rate (measurements.csv). This is the pattern of MercuryDPM's silo drivers (fill, settle, open)
# and of the silo-flow-zones application (S10 of the paper, coarse-grained in the next issue), written in the
# case instead of a driver.
#
# Geometry: 40 mm wide (x), 6 mm deep (y, between two glass plates: 3 d, so the flow is nearly planar), a bed
# ~45 mm high once settled; the floor is two polygons either side of the slot at x in [-5, 5] mm; the plate closes the slot at
# z = 0 (walls[4]). Hertz + Mindlin, friction 0.5, restitution 0.6, E softened to 1e7 Pa (docs/stiffness-guide.md).
#
# Measured (this case as committed): the event fired at t ~ 0.15 s; from 0.24 to 0.48 s the count fell steadily
# from 1,246 to 951 beads, 1,230 beads/s = 0.012 kg/s, 2.0 kg/s per metre of depth. Beverloo's law for a slot,
# W = C rho_b sqrt(g) (D - k d)^(3/2) per unit depth, with rho_b ~ 1500 kg/m^3, k = 1.5 and d = 1.95 mm, gives
# that rate for C ~ 0.7, within the range reported for slots (not a validation: validation/hopper_discharge
# checks Beverloo's law).
#
# Size and cost: 1,330 beads, 0.5 s (settling, then ~0.35 s of discharge), 134,600 steps: 107 s on one core here
# (1.6 million particle-steps/s: seven walls, each tested against every bead; issue 16 puts walls in the
# neighbour search). A study of the flow zones (S10) needs a silo ~20 d wide and ~40 d high (~10,000 beads in
# this depth, 2 s): ~7 times the beads and 4 times the steps, about 50 minutes here.
simulation:
  name: silo
  end_time: 0.5 s
  domain: {min: [-0.021, -0.0005, -0.03], max: [0.021, 0.0065, 0.08]}
  gravity: [0, 0, -9.81]
  seed: 3

species:
  - {name: glass, density: 2500 kg/m^3, youngs_modulus: 1e7 Pa, poisson_ratio: 0.25}

contact_laws:
  - normal: {type: hertz, restitution: 0.6}
    tangential: {type: mindlin, friction: 0.5}

particles:
  # A simple cubic lattice (spacing 2.1 mm: 19 x 2 x 35 sites) with random radii and a little random velocity:
  # it collapses into a disordered bed in ~0.1 s.
  - type: lattice
    species: glass
    spacing: 2.1 mm
    radius: {type: uniform, min: 0.9 mm, max: 1.05 mm}
    region: {min: [-0.02, 0, 0.001], max: [0.02, 0.006, 0.0745]}
    random_velocity: 0.05 m/s

walls:
  - {type: plane, species: glass, point: [-0.02, 0, 0], normal: [1, 0, 0]}       # left
  - {type: plane, species: glass, point: [0.02, 0, 0], normal: [-1, 0, 0]}       # right
  - {type: plane, species: glass, point: [0, 0, 0], normal: [0, 1, 0]}           # back plate
  - {type: plane, species: glass, point: [0, 0.006, 0], normal: [0, -1, 0]}      # front plate
  # walls[4]: the orifice plate, removed by the event 'open'
  - {type: polygon, species: glass, corners: [[-0.005, 0, 0], [0.005, 0, 0], [0.005, 0.006, 0], [-0.005, 0.006, 0]]}
  - {type: polygon, species: glass, corners: [[-0.02, 0, 0], [-0.005, 0, 0], [-0.005, 0.006, 0], [-0.02, 0.006, 0]]}
  - {type: polygon, species: glass, corners: [[0.005, 0, 0], [0.02, 0, 0], [0.02, 0.006, 0], [0.005, 0.006, 0]]}

boundaries:
  - {type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, -0.02]}}

measurements:
  - {name: ke, type: kinetic_energy}
  - {name: in_silo, type: count, region: {min: [-0.021, -0.001, 0], max: [0.021, 0.007, 0.08]}}

events:
  - name: open
    when: "ke < 1e-7 && t > 0.1"
    check_every: 200
    actions: [{type: disable_wall, wall: 4}]

outputs:
  - {type: vtk, interval: 0.01 s}
  - {type: measurement_series, interval: 0.005 s}

stages:
  - type: final_state
