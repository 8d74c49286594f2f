# Chute flow: a layer of about 1,400 glass beads (2 mm, ~10 d deep) flowing down a rough incline at 30 degrees,
# periodic in x (downhill) and y (across): a piece of an endless chute. The slope is in gravity, tilted by 30
# degrees: g = 9.81 (sin 30, 0, -cos 30) m/s^2; the base is the plane z = 0, x runs downhill.
# The base is rough: a random monolayer of fixed glass beads of the same size glued to the floor (a rough_base
# of held particles, docs/held-particles.md; random sequential placement at a coverage of 0.5, on a plane wall
# at z = 0 that catches what sinks into its holes). A flat base alone would let the layer slide on it rather
# than shear.
#
# Physics: between the angle at which such a layer stops and the one at which it accelerates without bound,
# a layer on a rough base reaches a steady flow with Bagnold's velocity profile u(z) ~ H^(3/2) - (H - z)^(3/2)
# (Silbert et al. 2001, Phys. Rev. E 64, 051302; Pouliquen 1999). Hertz + Mindlin, friction 0.5, restitution
# 0.6. Measured on this base (0.6 s runs): at 24 and at 27 degrees the layer comes to rest (kinetic energy
# ~1e-10 J); at 30 it flows, still speeding up at 0.3 s (translational energy 4e-4 J, a mean speed of
# ~0.2 m/s). The steady range of this base lies near 28-30 degrees. E is softened to 1 MPa, ten times softer than the other examples: the pressure at the base, 270 Pa,
# gives overlaps (rho g H / E)^(2/3) ~ 0.4% of d, and the angle of repose and the hopper's rate are the same
# at 1 MPa as at 10 MPa (docs/stiffness-guide.md): 2.5 times fewer steps buy a longer flow.
#
# Size and cost: 1,400 beads on 81 base beads, 0.3 s, ~30,000 steps: 17 s on one core here (2.7 million
# particle-steps/s). 0.3 s is the start
# of the flow: the layer settles and starts to move (energy.csv: translational_energy). A steady state needs
# several seconds and, for a clean Bagnold profile, a wider and longer cell (e.g. 40 d x 20 d x 20 d, ~14,000
# beads, 10 s): 10 times the beads and 33 times the steps, ~1.6 hours here. To carry this run on: a copy with a later
# end_time, run with `dpmapp run longer.yaml --restart <run>/checkpoints/<checkpoint>`, or
# `dpmapp run cases/chute.yaml --set simulation.end_time=3s`.
simulation:
  name: chute
  end_time: 0.3 s
  domain: {min: [0, 0, 0], max: [0.032, 0.016, 0.08]}
  gravity: [4.905, 0, -8.496]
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
  # cells in x and y, so it continues across the periodic faces; 7 cells high. It settles on the base in
  # ~0.05 s while it starts to flow.
  - type: lattice
    species: [glass]
    arrangement: fcc
    spacing: 2.2627 mm
    radius: {type: uniform, min: 0.95 mm, max: 1.05 mm}
    region: {min: [0, 0, 0.0023], max: [0.032, 0.016, 0.0247]}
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
    interval: 0.02 s
  - type: energy_series
    interval: 0.01 s

stages:
  - type: final_state
  # Depth profiles of the flow (docs/coarse-graining.md): averaged over the periodic x and y and over the samples
  # of the last 0.1 s, every 5 ms; Lucy kernel one mean diameter wide. chute_output/profile.csv and profile.h5.
  - type: cg
    file: profile
    average: xy
    points: [60]
    max: [0.032, 0.016, 0.03]
    kernel: lucy
    width_in_diameters: 1
    start: 0.2 s
    interval: 0.005 s
    fields: [volume_fraction, density, velocity, stress, stress_ratio, shear_rate, interaction_force]
