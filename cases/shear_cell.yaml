# A plane shear cell (Couette flow): 1,320 glass beads (1.8-2 mm) between two parallel plates 19 mm (~10 d)
# apart, the lower moving at -0.2 m/s and the upper at +0.2 m/s along x, periodic in x and y, no gravity:
# simple shear at a nominal rate 2 V / H = 21 s^-1 and a fixed volume (solid fraction 0.54).
# The beads start as an FCC lattice with random velocities; the plates' friction drags the layers next to
# them, and the shear spreads into the bulk as a dense, collisional flow (Campbell 1990, Annu. Rev. Fluid Mech.
# 22, 57). The plates are smooth, so the beads slip on them: at 1 s (hdf5 snapshots, velocity by height) the
# layers next to the plates move at ~0.06 m/s, 30% of the plates' speed, and the profile across the bulk is
# still forming (-0.02 to +0.016 m/s in the inner layers). A rough plate (glued beads) needs fixed particles,
# which dpmapp does not have yet (issue 13); a moving mesh of grooves (as the chute's base) cannot stay inside
# a periodic domain (walls have no periodic images). The plates speed up over the first 0.05 s (the velocity
# expressions) so the lattice is not hit at once.
#
# Physics: Hertz + Mindlin, friction 0.5 between beads and 1.0 on the plates (their only grip), restitution
# 0.9 (a more dissipative gas cools faster than smooth plates heat it), E softened to 10 MPa: impacts at
# ~0.2 m/s press in by (rho v^2 / E)^(2/5) ~ 1% of d. The work of the plates turns into heat in the contacts
# (summary.json: work_by_walls, dissipated_or_stored_in_contacts).
#
# Size and cost: 1,320 beads, 1.0 s (a nominal shear strain of 21), 269,000 steps: 56 s on one core here.
# A full study (strain 200, to a steady profile; a cell 20 d high and wider: ~10,000 beads) is ~75 times
# more: ~1.2 hours here.
simulation:
  name: shear_cell
  end_time: 1.0 s
  domain: {min: [0, 0, 0], max: [0.032, 0.014545, 0.019]}
  seed: 13

species:
  - name: glass
    density: 2500 kg/m^3
    youngs_modulus: 1e7 Pa        # softened (glass: 63 GPa)
    poisson_ratio: 0.25
  - name: steel
    density: 7800 kg/m^3
    youngs_modulus: 1e7 Pa
    poisson_ratio: 0.3

contact_laws:
  - species: [glass, glass]
    normal: {type: hertz, restitution: 0.9}
    tangential: {type: mindlin, friction: 0.5}
  - species: [glass, steel]
    normal: {type: hertz, restitution: 0.9}
    tangential: {type: mindlin, friction: 1.0}   # the plates' grip: smooth plates drag only by friction

particles:
  # FCC cells of side 32 mm / 11 (spacing 2.057 mm): whole cells fill the period, 11 x 5 in x and y, so the
  # lattice continues across the periodic faces; 6 cells high, the lowest and highest sites 1 mm from the
  # plates. 1,320 sites, radii uniform in 0.9-1.0 mm: solid fraction 0.54.
  - type: lattice
    species: [glass]
    arrangement: fcc
    spacing: 2.05697 mm
    radius: {type: uniform, min: 0.9 mm, max: 1.0 mm}
    region: {min: [0, 0, 0.0003], max: [0.032, 0.014545, 0.01776]}
    random_velocity: 0.1 m/s

walls:
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 0, 1], velocity: ["-0.2 * min(t / 0.05, 1)", 0, 0]}
  - {type: plane, species: steel, point: [0, 0, 0.019], normal: [0, 0, -1], velocity: ["0.2 * min(t / 0.05, 1)", 0, 0]}

boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}

outputs:
  - type: vtk
    interval: 0.01 s
  - type: energy_series
    interval: 0.005 s
  - type: hdf5                   # positions and velocities: the velocity profile u_x(z)
    interval: 0.05 s
    contacts: false

stages:
  - type: final_state
