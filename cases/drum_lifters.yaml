# The drum of cases/drum.yaml with six lifters, turning twice as fast (6 rad/s, 57 rpm; Froude number
# Omega^2 R / g = 0.11): the lifters, flat bars 6 mm (2 d) high along the whole length of the drum, carry beads
# up past the angle of repose and drop them across the drum (cascading and cataracting: the regime of dryers
# and mixers). Each lifter is a polygon wall turning about the drum's axis with the cylinder and the end plates
# (one angular velocity for all, written once: the YAML anchor &spin); a polygon is touched from both sides.
# The bed starts as in cases/drum.yaml, from a slightly narrower lattice that stays clear of the lifters.
#
# Physics: as cases/drum.yaml (Hertz, Mindlin, E softened to 10 MPa, restitution 0.6, friction 0.4). The beads
# thrown by the lifters land at up to ~0.5 m/s, where the overlap is (rho v^2 / E)^(2/5) ~ 1% of d: still fine.
# A rough wall instead of lifters would need particles glued to the cylinder (fixed particles: issue 13).
#
# Size and cost: 672 beads, 0.8 s (0.76 of a turn: each lifter goes once through the bed), 138,000 steps:
# 94 s on one core here, 1.0 million particle-steps per second against the plain drum's 2.7 million: every
# wall is tested against every bead at every step (no neighbour search for walls), and this drum has nine.
# A full study (10 turns, a drum 20 d long, ~2,000 beads) costs ~40 times this run: ~1 hour here.
simulation:
  name: drum_lifters
  end_time: 0.8 s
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
    region: {min: [-0.018, 0.0017, -0.0195], max: [0.018, 0.0193, 0.018]}
    random_velocity: 0.05 m/s

walls:
  # The drum, axis along y, turning at 6 rad/s about +y; the end plates and the lifters turn with it.
  - {type: cylinder, species: steel, point: [0, 0, 0], axis: [0, 1, 0], radius: 0.03, particles: inside,
     angular_velocity: &spin [0, 6, 0]}
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 1, 0], angular_velocity: *spin}
  - {type: plane, species: steel, point: [0, 0.021, 0], normal: [0, -1, 0], angular_velocity: *spin}
  # Six lifters at 30, 90, ..., 330 degrees in the x-z plane, from r = 24 mm to 29.9 mm (just inside the drum:
  # a polygon touching the cylinder exactly would leave no gap for a bead either way), plate to plate.
  - {type: polygon, species: steel, rotation_centre: [0, 0, 0], angular_velocity: *spin,
     corners: [[0.02078, 0, 0.012], [0.02589, 0, 0.01495], [0.02589, 0.021, 0.01495], [0.02078, 0.021, 0.012]]}
  - {type: polygon, species: steel, rotation_centre: [0, 0, 0], angular_velocity: *spin,
     corners: [[0, 0, 0.024], [0, 0, 0.0299], [0, 0.021, 0.0299], [0, 0.021, 0.024]]}
  - {type: polygon, species: steel, rotation_centre: [0, 0, 0], angular_velocity: *spin,
     corners: [[-0.02078, 0, 0.012], [-0.02589, 0, 0.01495], [-0.02589, 0.021, 0.01495], [-0.02078, 0.021, 0.012]]}
  - {type: polygon, species: steel, rotation_centre: [0, 0, 0], angular_velocity: *spin,
     corners: [[-0.02078, 0, -0.012], [-0.02589, 0, -0.01495], [-0.02589, 0.021, -0.01495], [-0.02078, 0.021, -0.012]]}
  - {type: polygon, species: steel, rotation_centre: [0, 0, 0], angular_velocity: *spin,
     corners: [[0, 0, -0.024], [0, 0, -0.0299], [0, 0.021, -0.0299], [0, 0.021, -0.024]]}
  - {type: polygon, species: steel, rotation_centre: [0, 0, 0], angular_velocity: *spin,
     corners: [[0.02078, 0, -0.012], [0.02589, 0, -0.01495], [0.02589, 0.021, -0.01495], [0.02078, 0.021, -0.012]]}

outputs:
  - type: vtk
    interval: 0.02 s

stages:
  - type: final_state
