# Chute flow: a layer of about 1,400 glass beads (2 mm, ~10 d deep) flowing steadily down a rough incline at 26
# degrees, periodic in x (downhill) and y (across): a piece of an endless chute. The slope is in gravity, tilted
# by 26 degrees: g = 9.81 (sin 26, 0, -cos 26) m/s^2; the base is the plane z = 0, x runs downhill.
# The base is rough: a random monolayer of fixed glass beads of the same size glued to the floor (a rough_base
# of held particles, docs/held-particles.md; random sequential placement at a coverage of 0.5, on a plane wall
# at z = 0 that catches what sinks into its holes). A flat base alone would let the layer slide on it rather
# than shear.
#
# Physics: between the angle at which such a layer stops and the one at which it accelerates without bound,
# a layer on a rough base reaches a steady flow with Bagnold's velocity profile u(z) ~ H^(3/2) - (H - z)^(3/2)
# (Silbert et al. 2001, Phys. Rev. E 64, 051302; Pouliquen 1999). Hertz + Mindlin, friction 0.5, restitution
# 0.6. A layer at rest starts only above the angle at which a flowing one stops (Pouliquen 1999): measured on
# this base, from rest, 10 d deep, at 24-27 degrees it comes to rest and at 28-30 it flows (still speeding up
# after 2.5 s at 28); 20 d deep, it stops at 26 and at 25-28 keeps speeding up for 4 s (a deeper layer is
# faster and takes longer to settle into its steady state, ~H^2). So the lattice starts with a plug velocity of
# 0.3 m/s downhill: at 26 degrees, 10 d deep, the layer is steady from ~1.6 s on (translational energy
# 1.5e-3 J, +-5%), with a surface speed of 0.70 m/s and a volume fraction of 0.545 in the bulk.
# E is softened to 1 MPa, ten times softer than the other examples: the pressure at the base, 270 Pa,
# gives overlaps (rho g H / E)^(2/3) ~ 0.4% of d, and the angle of repose and the hopper's rate are the same
# at 1 MPa as at 10 MPa (docs/stiffness-guide.md): 2.5 times fewer steps buy a longer flow.
#
# The cg stage 'profile' gives the depth profiles of the steady flow (docs/coarse-graining.md), averaged over x, y
# and the last 2 s; validation/checks/chute_flow.py checks them against the momentum balance, tan(theta) and
# Bagnold's profile, and studies the kernel's width.
#
# Size and cost: 1,400 beads on 81 base beads, 4 s, 406,000 steps: 202 s on one core beside other jobs (3.0
# million particle-steps/s, with the validation's extra stages), about 100 s alone (6 million). A cleaner Bagnold profile needs a deeper layer (a wider and longer cell, e.g. 40 d x 20 d x
# 20 d, ~14,000 beads, and ~10 s to become steady): 10 times the beads and 2.5 times the steps, ~1 h here.
simulation:
  name: chute
  end_time: 4 s
  domain: {min: [0, 0, 0], max: [0.032, 0.016, 0.08]}
  gravity: [4.30042, 0, -8.81717]    # 9.81 m/s^2 at 26 degrees
  seed: 11

species:
  - name: glass
    density: 2500 kg/m^3
    youngs_modulus: 1e6 Pa        # softened (glass: 63 GPa); see the comment block
    poisson_ratio: 0.25
  - name: base                    # the glued beads: glass, held fixed (motions)
    density: 2500 kg/m^3
    youngs_modulus: 1e6 Pa
    poisson_ratio: 0.25
  - name: steel
    density: 7800 kg/m^3
    youngs_modulus: 1e6 Pa
    poisson_ratio: 0.3

contact_laws:                     # one law for every pair (glass, base and steel)
  - normal: {type: hertz, restitution: 0.6}
    tangential: {type: mindlin, friction: 0.5}

particles:
  - type: rough_base
    species: base
    radius: 1 mm
    surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    coverage: 0.5
  # An FCC lattice of whole cells of side 3.2 mm (spacing 3.2 mm / sqrt 2 = 1.13 d) filling the period, 10 x 5
  # cells in x and y, so it continues across the periodic faces; 7 cells high, moving downhill at 0.3 m/s. It
  # settles on the base in ~0.05 s while it flows.
  - type: lattice
    species: [glass]
    arrangement: fcc
    spacing: 2.2627 mm
    radius: {type: uniform, min: 0.95 mm, max: 1.05 mm}
    region: {min: [0, 0, 0.0023], max: [0.032, 0.016, 0.0247]}
    velocity: [0.3, 0, 0]
    random_velocity: 0.05 m/s

motions:
  - {type: fixed, species: base}

walls:
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 0, 1]}

boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}

outputs:
  - type: vtk
    interval: 0.1 s
  - type: energy_series
    interval: 0.01 s

stages:
  - type: final_state
  # Depth profiles of the steady flow (docs/coarse-graining.md): averaged over the periodic x and y and over the
  # samples of the last 2 s, every 2 ms; a Gaussian half a mean diameter wide (the fields do not depend on the
  # width from 0.1 d to 1.4 d here: validation/checks/chute_flow.py). chute_output/profile.csv, profile.h5, and a
  # plot of each field, profile_<field>.png.
  - type: cg
    file: profile
    average: xy
    points: [150]
    max: [0.032, 0.016, 0.03]
    kernel: gaussian
    width_in_diameters: 0.5
    start: 2 s
    interval: 0.002 s
    fields: [volume_fraction, density, velocity, stress, stress_ratio, shear_rate, granular_temperature, interaction_force]
    formats: [hdf5, csv, png]
