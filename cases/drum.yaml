# A rotating drum: 768 glass beads of 3 mm (the drum about 40% full) in a horizontal cylinder of radius 30 mm
# and length 21 mm (7 bead diameters) closed by two end plates that turn with it, at 3 rad/s (29 rpm).
# The Froude number Omega^2 R / g = 0.028 is in the rolling regime: after about a quarter turn the bed's free
# surface is a flat, steadily avalanching layer at the dynamic angle of repose (about 34 degrees here; the
# glass-glass friction 0.4, and the end plates, which add friction in a drum this short, set it).
# The bed starts as an FCC lattice in the square inscribed in the drum's lower half, collapses, and is turned.
#
# Physics: Hertz contacts with Mindlin friction. Young's modulus is softened from glass's 63 GPa to 10 MPa (the
# time step scales as E^(-2/5): 1.7e-7 s at 63 GPa, 5.8e-6 s here, 33 times fewer steps); the mean overlap
# is 0.13% of d (the largest 0.6%), and the angle of repose does not move (docs/stiffness-guide.md measures
# it from 0.1 MPa to 1 GPa). The end plates are plane walls spinning about the drum's axis: their surface velocity drags the beads
# like the cylinder's (a plate that did not turn would be a drum between fixed glass walls, another common set-up).
#
# Size and cost: 768 beads, 1.5 s (0.7 of a turn; the surface angle is steady from ~0.5 s), 260,000 steps:
# 75 s on one core here. The full version of such a study turns for several revolutions (10 s, 1.7 million
# steps: ~8 minutes here) in a longer drum (L = 20 d, ~2,200 beads: ~25 minutes for 10 s).
# cases/drum_lifters.yaml is the same drum with six lifters, faster: the lifting and cascading regime.
simulation:
  name: drum
  end_time: 1.5 s
  domain: {min: [-0.031, -0.001, -0.031], max: [0.031, 0.022, 0.031]}
  gravity: [0, 0, -9.81]
  seed: 3

species:
  - name: glass
    density: 2500 kg/m^3
    youngs_modulus: 1e7 Pa        # softened (glass: 63 GPa); see the comment block
    poisson_ratio: 0.25
  - name: steel
    density: 7800 kg/m^3
    youngs_modulus: 1e7 Pa        # softened like the beads: a wall contact is as stiff as a bead contact
    poisson_ratio: 0.3

contact_laws:
  - species: [glass, glass]
    normal: {type: hertz, restitution: 0.6}
    tangential: {type: mindlin, friction: 0.4}
  - species: [glass, steel]
    normal: {type: hertz, restitution: 0.6}
    tangential: {type: mindlin, friction: 0.4}

particles:
  # Radii uniform in 1.4-1.6 mm: a monodisperse lattice would stay crystalline in the bed.
  - type: lattice
    species: [glass]
    arrangement: fcc
    spacing: 3.3 mm
    radius: {type: uniform, min: 1.4 mm, max: 1.6 mm}
    region: {min: [-0.0195, 0.0017, -0.0195], max: [0.0195, 0.0193, 0.0195]}
    random_velocity: 0.05 m/s

walls:
  # The drum: axis along y (a VTK view along y shows the cross-section), turning at 3 rad/s about +y: the
  # wall at the bottom moves towards -x, the bed rises on the -x side.
  - {type: cylinder, species: steel, point: [0, 0, 0], axis: [0, 1, 0], radius: 0.03, particles: inside,
     angular_velocity: [0, 3, 0]}
  # End plates at y = 0 and y = 21 mm, turning with the drum about its axis.
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 1, 0], angular_velocity: [0, 3, 0]}
  - {type: plane, species: steel, point: [0, 0.021, 0], normal: [0, -1, 0], angular_velocity: [0, 3, 0]}

outputs:
  - type: vtk
    interval: 0.02 s
  - type: hdf5                   # positions for the angle of repose (docs/stiffness-guide/measure.py)
    interval: 0.1 s
    contacts: false

stages:
  - type: final_state
