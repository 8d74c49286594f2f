# A conical hopper discharging: 1,280 glass beads of 2 mm fill a funnel made of one analytic wall (an
# axisymmetric profile: a 30-degree cone, half-angle from the vertical, from an outlet of 12 mm = 6 d at
# z = 0 up to a radius of 20 mm at z = 24 mm, then a vertical cylinder to z = 70 mm). A plane plug under the
# outlet holds the bed while it settles and drops away at t = 0.12 s; the beads fall out through a delete_box
# 15 mm below the outlet, which counts them as removed. The mass flow rate is steady within ~10% from
# ~0.08 s after opening while the bed is emptying (a hopper's rate hardly depends on the fill height:
# Beverloo's W = C rho_b sqrt(g) (D - k d)^(5/2), for a flat-bottomed silo, is of the same order).
#
# Physics: Hertz contacts with Mindlin friction 0.5 (beads) and 0.3 (beads on the steel hopper), restitution
# 0.6. Young's modulus softened to 10 MPa (glass: 63 GPa): the time step is 33 times longer than at 63 GPa, and
# the discharge rate does not move with E down to ~1 MPa (docs/stiffness-guide.md measures it).
#
# Size and cost: 1,280 beads, 0.6 s, ~153,000 steps: about a minute on one core. The number of beads leaving
# per second is in summary.json (removed_during_run) and in energy.csv (column 'particles').
# A full-size study (a bed several outlet widths deep above the cone, 20,000 beads, 3 s of discharge) costs
# ~15 times the beads and 5 times the steps: about 75 times this run, 1.3 hours here.
simulation:
  name: hopper
  end_time: 0.6 s
  domain: {min: [-0.021, -0.021, -0.03], max: [0.021, 0.021, 0.071]}
  gravity: [0, 0, -9.81]
  seed: 5

species:
  - name: glass
    density: 2500 kg/m^3
    youngs_modulus: 1e7 Pa        # softened (glass: 63 GPa)
    poisson_ratio: 0.25
  - name: steel
    density: 7800 kg/m^3
    youngs_modulus: 1e7 Pa        # softened like the beads
    poisson_ratio: 0.3

contact_laws:
  - species: [glass, glass]
    normal: {type: hertz, restitution: 0.6}
    tangential: {type: mindlin, friction: 0.5}
  - species: [glass, steel]
    normal: {type: hertz, restitution: 0.6}
    tangential: {type: mindlin, friction: 0.3}

particles:
  # An FCC lattice in the square inscribed in the cylinder, above the cone; it falls ~20 mm into the funnel.
  # Radii uniform in 0.95-1.05 mm (a monodisperse bed would crystallise on the cone).
  - type: lattice
    species: [glass]
    arrangement: fcc
    spacing: 2.15 mm
    radius: {type: uniform, min: 0.95 mm, max: 1.05 mm}
    region: {min: [-0.013, -0.013, 0.026], max: [0.013, 0.013, 0.042]}
    random_velocity: 0.05 m/s

walls:
  - {type: axisymmetric, species: steel, point: [0, 0, 0], axis: [0, 0, 1],
     radii: [0.006, 0.020, 0.020], heights: [0, 0.024, 0.070]}
  # The plug: a plane under the outlet, dropping away at 20 m/s from t = 0.12 s.
  - {type: plane, species: steel, point: [0, 0, 0], normal: [0, 0, 1], velocity: [0, 0, "t > 0.12 ? -20 : 0"]}

boundaries:
  - {type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, -0.015]}}

outputs:
  - type: vtk
    interval: 0.01 s
  - type: energy_series          # 'particles' column: beads still in the hopper, for the discharge rate
    interval: 0.005 s

stages:
  - type: final_state
