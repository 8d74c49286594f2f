# Breaking size-segregation wave in a moving-bed channel: application S4 of the MercuryDPM applications paper
# (Weinhart et al. 2017, Part B, §2.4 and Fig. 2.4; van der Vaart et al.'s moving-bed simulations). A bidisperse
# layer (large/small diameter 2.4, equal solid volumes) flows down a rough bed inclined at 20 degrees, between
# two end walls, periodic across the slope (y). The bed is a conveyor belt of held particles that drags the
# bottom layers upslope while the surface avalanches downslope, so that the flow as a whole stays put in the
# lab frame. The shear segregates the layer (large up, small down); the surface carries the large grains
# downslope, the belt carries the small ones upslope, and the steady state is a large-rich front at the
# downslope end, a small-rich tail at the upslope end and, between them, the breaking size-segregation wave
# (BSS): the small-rich lower layer and the large-rich upper layer overlap and the large grains that the belt
# drags under the front rise through the small ones again (a recirculation). The check is
# validation/checks/moving_bed.py (the paper's findings as criteria, figures in validation/results/).
#
# Units: sim units of the source, r_s = 0.5 (d_s = 1), density 6/pi (a small grain's mass is 1), g = 1; numbers
# are read as SI, so the scene is dimensionless (time in sqrt(d_s/g)). Gravity (sin 20, 0, -cos 20): x is
# downslope, z normal to the bed.
#
# Parameters and why (the design notes' S4, docs/design/APPLICATIONS.md, proposed from van der Vaart's
# driver Drivers/USER/Kasper/Belt.cpp and Denissen's BidispersedBelt.cc; the drivers are not copied):
# - radii 0.5 and 1.2 (the paper's ratio 2.4; the driver has 1.4); equal solid volumes asked, 1453 small + 105 large
#   (the design notes' 5,000 + 362 for W = 11, L = 95, scaled to this channel at the same depth: a solid
#   height of 5.1 d_s, a layer ~9 d_s = 3.7 d_l deep). The fill draws each grain's species at random with these
#   weights, so the run gets 1,437 small + 121 large: a small-grain volume share of 0.462, not 0.5.
# - linear spring-dashpot, e = 0.1 for every pair of masses, k_t = 2/7 k_n of each pair, mu = 0.5 for every pair
#   (grains, belt, end walls). DEVIATIONS: t_c = 0.02 (the driver's 1/200 = 0.005 needs dt = 1e-4: four times
#   the cost; t_c = 0.02 sqrt(d_s/g) is still stiff, weight overlaps ~1e-4 d_s and the fill's impacts (7.5 sqrt(g d_s)) < 10% of a
#   radius, in the range where dense-flow rheology does not depend on the stiffness), dt = t_c/50 = 4e-4
#   given (the default would resolve the dashpot's rate, 10 times finer). dpmapp's linear_coulomb has no
#   tangential dashpot (the driver's gamma_t = gamma_n).
# - the belt: a square lattice of held r = 0.4 particles at spacing 5/6 (one layer: the small grains, r = 0.5,
#   cannot pass its holes, so no floor wall is needed under it), 72 x 6 sites, moved by a `conveyor` along x
#   with a wrap over the whole domain length [0, 60] (the spacing divides both periods, so the lattice has no
#   seam in x or y). The driver's bed is a multilayer of r = 0.4 fixed particles; a random monolayer
#   (rough_base's `random`) has holes a small grain falls through, and the `hexagonal` lattice loses one site per
#   shifted row at the periodic seam in y. End walls (plane walls) at x = 0.8 and L - 0.8, as in the driver; the
#   belt's particles run under them (held particles feel no walls) and wrap between x = 60 and 0, where no
#   free grain reaches.
# - the angle 20 degrees (the driver; Denissen's variant has 22): the layer flows at it (a periodic strip of
#   this layer on a fixed bed flows at a mean 0.9 sqrt(g d_s)), slowly: the surface in the lab frame moves
#   downslope at ~0.25 while the bottom moves upslope at ~0.35-0.6.
# - the belt speed from a controller: the measurement x_com is the volume-weighted x-centroid of the free
#   grains (the driver's), the target L/2 = 30. The law is the driver's own, v_belt += -(x_com - L/2)/2000
#   every 50,000 steps of 1e-4 (5 time units): a pure integral law, I = 1e-4 per time unit squared, applied
#   every 12,500 steps of 4e-4. Faster laws were tried and are worse here: x_com is a poor handle on the belt.
#   Open-loop steps of the belt speed at L = 60 (from a developed flow) move x_com by a transient of ~10 d_s
#   per unit speed that peaks after ~25 time units and decays to a static gain of only ~2-5 d_s per unit speed:
#   with zero net flux at every x the layer re-levels itself (the surface slope adjusts, and this flow near
#   its stopping angle is very sensitive to slope), so x_com stays within ~1 d_s of L/2 for any belt speed
#   between -0.8 and -1.2, while the belt speed redistributes the species. A PI law (P = 0.2, I = 0.01, every
#   0.5) rang with a period of ~60 (belt +-10 % in the second half at L = 40 and 95); a pure integral law with I = 0.008 (every
#   0.5; its slow mode 1/(I K_s) ~ 50) rang with a period of ~130, the belt between -0.75 and -1.25 (28 %),
#   and each swing stirred the segregation pattern. The driver's slow law trims (the belt moved by 2.6 % over
#   the 500 time units) and leaves the pattern alone. Like the driver, it starts the belt at a known speed:
#   the conveyor's `speed` -1.0 (measured: the belt that held x_com at L/2 on average in the runs above)
#   until the first update, and since dpmapp's PID has no initial output the first update (t = 5) reads a
#   target 2000 lower, which charges the integral to 1e-4 x 5 x 2000 = 1.0: the belt stays at -1.0 and the
#   target is L/2 from then on. The limits [-3, 0.5] are never reached.
# - the fill: random_box over the channel, well mixed, falling from up to z = 32 under the tilted gravity (it
#   lands by t ~ 10, slid ~3 d_s downslope on average); no pre-segregation.
# - the analysis: `cg` stages, Lucy kernel of support radius 2 d_s, averaged over y, resolved on a 0.5 d_s grid
#   in x and z, time-averaged over the second half (cg_half: one frame over t = 250..500) and over its two
#   halves (cg_windows: t = 250..375 and 375..500; `end` just below the end time, otherwise the last sample
#   opens a third window of one sample); fields: volume fraction, species volume fractions (nu_s, nu_l, so that
#   phi_s = nu_s/(nu_s + nu_l)), density and velocity, per species too (the large grains' recirculation).
#
# Size and cost: REDUCED, W = 5 (2 d_l), L = 60, T = 500: 1,558 free + 432 held particles, 1.25e6 steps,
# 2.5e9 particle-steps. Measured here (2 shared cores, `time`): 4 min 56 s wall alone (4 min 40 s CPU,
# 8.4e6 particle-steps/s), 7 min 57 s wall beside other jobs (4 min 41 s CPU).
# What it shows at this size (validation/README.md, 'moving_bed'): the recirculation (bottom upslope, top
# downslope, one zero-velocity surface at z ~ 5 over the whole channel, the large grains carried upslope below
# it and downslope above it) and a steady belt, but NOT the paper's separated ends: the large grains that sink
# to the small-rich bottom are carried upslope by the belt almost to the upslope wall before they rise again,
# so the BSS fills the channel (mixed from x = 5 to 55), the pure ends are ~5 d_s long, phi_s = 0.70 over the
# upslope 20 % and 0.24 over the downslope 20 %; the species separate most at t ~ 200 and partly remix after.
# L = 40 (T = 300, the PI law), 60 and 95 (T = 400, started from a fill separated into a small upslope and a
# large downslope half) all end like this: the mixed region spans the channel but for 5-10 d_s at each end.
# Full size (the design notes': W = 11, L = 95, ~5,400 free + ~1,500 held grains): T = 200 at the driver's
# t_c = 0.005 (dt = 1e-4) is 2e6 steps x 6,900 = 1.4e10 particle-steps, ~30 min at the rate above; whether the
# ends separate there (the wider channel, and T longer: the large grains' transit L/0.25 ~ 400 time units at
# this angle) is not known from these runs; T = 1,000 with t_c = 0.02 as here: 1.7e10, ~35 min.
# To run it: `dpmapp run cases/moving_bed.yaml`; the check: `run_validation.py DPMAPP --tier long --only moving_bed`.
simulation:
  name: moving_bed
  end_time: 500
  time_step: 4e-4
  domain: {min: [0, 0, 0], max: [60, 5, 40]}
  gravity: [0.34202014, 0, -0.93969262]      # g = 1 at 20 degrees: (sin 20, 0, -cos 20)
  seed: 1

species:
  - {name: small, density: 1.9098593171}     # 6/pi: a small grain (d = 1) has mass 1
  - {name: large, density: 1.9098593171}
  - {name: belt, density: 1.9098593171}      # the held bed and the end walls

contact_laws:
  # e = 0.1, t_c = 0.02 for every pair; k_t = 2/7 k_n, k_n = m_eff (pi^2 + ln^2 e) / t_c^2 = 37,929 m_eff with
  # m_eff = 0.5 (small-small), 0.9325 (small-large), 6.912 (large-large), 1 and 13.824 (a grain on the belt or a
  # wall: the grain's mass). mu = 0.5 everywhere.
  - species: [small, small]
    normal: {type: linear_spring_dashpot, restitution: 0.1, contact_duration: 0.02}
    tangential: {type: linear_coulomb, stiffness: 5418.4, friction: 0.5}
  - species: [small, large]
    normal: {type: linear_spring_dashpot, restitution: 0.1, contact_duration: 0.02}
    tangential: {type: linear_coulomb, stiffness: 10105.8, friction: 0.5}
  - species: [large, large]
    normal: {type: linear_spring_dashpot, restitution: 0.1, contact_duration: 0.02}
    tangential: {type: linear_coulomb, stiffness: 74903.9, friction: 0.5}
  - species: [small, belt]
    normal: {type: linear_spring_dashpot, restitution: 0.1, contact_duration: 0.02}
    tangential: {type: linear_coulomb, stiffness: 10836.8, friction: 0.5}
  - species: [large, belt]
    normal: {type: linear_spring_dashpot, restitution: 0.1, contact_duration: 0.02}
    tangential: {type: linear_coulomb, stiffness: 149807.8, friction: 0.5}
  # (no belt-belt law: held particles feel neither each other nor walls)

particles:
  - type: rough_base                          # the belt: 72 x 6 held particles
    species: belt
    radius: 0.4
    surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    arrangement: square
    spacing: 0.8333333333333334               # 5/6: 72 sites along L = 60, 6 across W = 5
  - type: random_box                          # the mixture, equal solid volumes (760.8 and 760.0)
    species: [small, large]
    fractions: [1453, 105]
    radii: [0.5, 1.2]
    count: 1558
    region: {min: [1.3, 0, 1.3], max: [58.7, 5, 32]}
    max_attempts: 100000

motions:
  - {type: conveyor, species: belt, direction: [1, 0, 0], speed: -1.0, wrap: [0, 60]}   # until the controller's first update

walls:
  - {type: plane, species: belt, point: [0.8, 0, 0], normal: [1, 0, 0]}      # upslope end
  - {type: plane, species: belt, point: [59.2, 0, 0], normal: [-1, 0, 0]}    # downslope end

boundaries:
  - {type: periodic, axis: y}

measurements:
  - {name: x_com, type: centre_of_mass, component: x, weight: volume}       # what the controller holds at L/2
  - {name: x_small, type: centre_of_mass, component: x, weight: volume, species: [small]}
  - {name: x_large, type: centre_of_mass, component: x, weight: volume, species: [large]}
  - {name: kinetic_energy, type: kinetic_energy}

controllers:
  - name: belt
    measurement: x_com
    target: "t < 7.5 ? -1970 : 30"            # L/2 = 30; 2000 lower for the first update only (see the header)
    integral: 1e-4                            # per time unit^2: the driver's law (see the header); no P, no D
    limits: [-3, 0.5]
    every_steps: 12500                        # every 5 time units (the driver's 50,000 steps of 1e-4)
    actuator: {type: conveyor_speed, motion: 0}

outputs:
  - {type: measurement_series, interval: 0.5}
  - {type: hdf5, interval: 10, contacts: false}

stages:
  - {type: cg, file: cg_half, kernel: lucy, width: 2, average: y, points: [120, 40], min: [0, 0, 0],
     max: [60, 5, 20], mode: average, start: 250, interval: 0.25, species: [small, large], per_species: true,
     fields: [volume_fraction, species_volume_fraction, density, velocity], formats: [hdf5, vtk]}
  - {type: cg, file: cg_windows, kernel: lucy, width: 2, average: y, points: [120, 40], min: [0, 0, 0],
     max: [60, 5, 20], mode: average, start: 250, end: 499.9, window: 125, interval: 0.25,
     species: [small, large], per_species: true,
     fields: [volume_fraction, species_volume_fraction, density, velocity], formats: [hdf5]}
  - {type: final_state}
