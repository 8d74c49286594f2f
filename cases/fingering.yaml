# Fingering of a bidisperse avalanche, gate-release variant: the scene of the MercuryDPM applications paper
# §2.5 (Weinhart et al. 2017, Part B, Fig. 2.5). A mixture of small slippery grains (red in the paper) and large
# rough ones (blue: twice the diameter, more sliding and rolling friction) is released from a reservoir through a
# gate down a rough incline at 28 degrees, periodic across the slope (y). The front starts straight and, with
# rolling resistance on the large grains, breaks into fingers: segregation lifts the large grains to the top,
# the faster top carries them to the front, the rough large-grain front slows and the small-rich flow behind
# pushes through it. The paper's finding: sliding friction alone, even unphysically high, does not slow the
# large grains enough; rolling resistance (Iwashita-Oda type) does. The check is validation/checks/fingering.py.
#
# Parameters (source: Tsang's MercuryDPM driver Drivers/USER/jmft2/Fingering, MaserFingering.cpp and its
# w20-tto5.config, as transcribed in the project's design notes for application S5; the driver itself is not
# copied). Sim units: g = 1, density 1, lengths in units where the small radius is 0.05 (numbers are read as
# SI, so "1 m/s^2" etc.: the scene is dimensionless; in these units the numbers are the source's, directly
# comparable). Small r = 0.05 +-10%, large r = 0.1 +-20% (uniform), 80% small by number (67% large by volume);
# sliding friction tan 5 deg (small), tan 15 deg (large, base, walls); rolling friction tan 1 deg, tan 7 deg;
# linear spring-dashpot t_c = 0.05, e = 0.01, dt = 1e-3 (given: the default would resolve the damping of
# e = 0.01, 20 times finer); k_t = 2/7 k_n, k_r = 2/5 k_n, gamma_r = 2/5 gamma_n (see contact_laws). Not as in
# the source: dpmapp's linear_coulomb has no tangential dashpot (the source's gamma_t = 2/7 gamma_n); the
# stiffnesses of the tangential and rolling springs are those of the pair's mean-size particles (the normal law,
# given by t_c and e, holds for every pair of masses).
#
# The protocol: the reservoir x in [-3, 0] behind the gate (walls[2], x = 0) is filled by random_box (15,500
# particles, solid volume 20) and settles under a WEAK VERTICAL gravity 0.2: the contacts are soft (t_c = 0.05),
# and a fall from the top of the fill box at g = 1 overlaps the first grains to reach the bed by more than half
# their radius (the run stops). At t = 7 the event fill_done tilts gravity to g = 1 at 28 degrees,
# (sin 28, 0, -cos 28), and disables the gate. The base: a random monolayer of fixed r = 0.1 grains (rough_base,
# coverage 0.45; the source's settled monolayer is denser, N = W L / (4 r^2), which sequential placement cannot
# reach) on a plane wall at z = 0 that catches what sinks into its holes. Grains that leave x = 22 are deleted.
#
# Size and cost: REDUCED. W = 8 across, a reservoir 3 long (settled depth ~1.4 = 7 d_L), a runout of 22,
# t = 42 (35 after the release): 15,500 free + 2,900 held grains, 42,000 steps, 7.7e8 particle-steps. Measured
# here (2 shared cores, `time`): 11 min 21 s wall beside a compile, 10 min 8 s alone (9 min 50 s CPU), 1.1-1.3e6
# particle-steps/s (measured when the contacts with rolling resistance took the general contact kernel; the
# control without rolling resistance, on a compiled kernel: 8 min 21 s wall, 1.54e6 particle-steps/s). They now
# have a compiled kernel of their own (the same numbers bit for bit); the first 9 s measured side by side on a
# loaded machine: 85 s CPU general, 82 s compiled, 66 s compiled with simulation.neighbour_skin: 0.03 (6.6 steps
# per list rebuild by default in the dam break, 21 with it: see summary.json cost.neighbour_list).
# What it shows at this size: strong segregation, a front of large grains, and an avalanche that comes nearly
# to rest by t = 42 (kinetic energy down 20-fold from its peak) with a front that stays straight: std(x_f)
# ~2 d_L, the roughness of any front of grains this size, and no fingers (validation/README.md, 'fingering').
# The full size of the source (application S5 of the design notes): W = 20, L = 60, a released volume of 200
# through a Maser, T = 250: ~1.6e5 free + 3e4 held grains, 2.5e5 steps, ~4e10 particle-steps:
# ~9.5 hours on one core here at the rate above (the design notes' 40 minutes assumed 2e7 particle-steps/s).
# A gate-release run of that size: a reservoir of solid volume 200 (1.55e5 grains) behind the gate, W = 20,
# L = 60, T = 250: the same count and cost. The design notes' intermediate size (W = 10, L = 40, volume 75,
# T = 100: 5.8e4 grains, 1e5 steps): ~1.4 h.
# To run it: `dpmapp run cases/fingering.yaml`; the controls of the check (no rolling resistance with
# tan 60 deg sliding friction; monodisperse small, large): `python validation/checks/fingering.py write DIR`.
simulation:
  name: fingering
  end_time: 42
  time_step: 1e-3
  domain: {min: [-3.3, 0, -0.3], max: [22, 8, 6]}
  gravity: [0, 0, -0.2]               # filling: weak and vertical (see the header); the event fill_done tilts it
  outside_domain: delete
  max_overlap: 0.75                   # the negative control (no rolling resistance) reaches 50% of a radius in
                                      # the dam break (t_c = 0.05 is soft); the limit only stops a run, so it
                                      # changes no result of a run that stays below it
  seed: 5

species:
  - {name: small, density: 1}
  - {name: large, density: 1}
  - {name: base, density: 1}          # the glued bed and the walls: the large species' friction

contact_laws:
  # normal: t_c = 0.05, e = 0.01 for every pair of masses; tangential k_t = 2/7 k_n and rolling k_r = 2/5 k_n,
  # gamma_r = 2/5 gamma_n of the pair's mean-size particles (k_n = m_eff (pi^2 + ln^2 e) / t_c^2,
  # gamma_n = 2 m_eff |ln e| / t_c; m_eff = m_i m_j / (m_i + m_j), a held particle or wall: m_eff = m_i).
  # Friction: mu = tan 5 deg (small), tan 15 deg (large and base); rolling mu_r = tan 1 deg, tan 7 deg; mixed
  # pairs take the arithmetic mean (MercuryDPM's default mixing of friction coefficients).
  - species: [small, small]
    normal: {type: linear_spring_dashpot, restitution: 0.01, contact_duration: 0.05}
    tangential: {type: linear_coulomb, stiffness: 0.930, friction: 0.0875}
    rolling: {type: spring_dashpot_slider, stiffness: 1.302, damping: 0.0193, friction: 0.01746}
  - species: [large, large]
    normal: {type: linear_spring_dashpot, restitution: 0.01, contact_duration: 0.05}
    tangential: {type: linear_coulomb, stiffness: 7.44, friction: 0.2679}
    rolling: {type: spring_dashpot_slider, stiffness: 10.41, damping: 0.154, friction: 0.1228}
  - species: [small, large]
    normal: {type: linear_spring_dashpot, restitution: 0.01, contact_duration: 0.05}
    tangential: {type: linear_coulomb, stiffness: 1.653, friction: 0.1777}
    rolling: {type: spring_dashpot_slider, stiffness: 2.314, damping: 0.0343, friction: 0.0701}
  - species: [small, base]
    normal: {type: linear_spring_dashpot, restitution: 0.01, contact_duration: 0.05}
    tangential: {type: linear_coulomb, stiffness: 1.86, friction: 0.1777}
    rolling: {type: spring_dashpot_slider, stiffness: 2.60, damping: 0.0386, friction: 0.0701}
  - species: [large, base]
    normal: {type: linear_spring_dashpot, restitution: 0.01, contact_duration: 0.05}
    tangential: {type: linear_coulomb, stiffness: 14.88, friction: 0.2679}
    rolling: {type: spring_dashpot_slider, stiffness: 20.83, damping: 0.309, friction: 0.1228}
  # (no base-base law: held particles feel neither each other nor walls)

particles:
  - type: rough_base
    species: base
    radius: 0.1
    surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
    coverage: 0.45
  - type: random_box
    species: [small, large]
    fractions: [0.8, 0.2]
    radii:
      - {type: uniform, min: 0.045, max: 0.055}
      - {type: uniform, min: 0.08, max: 0.12}
    count: 15500
    region: {min: [-3, 0, 0.22], max: [0, 8, 4.6]}
    max_attempts: 20000

motions:
  - {type: fixed, species: base}

walls:
  - {type: plane, species: base, point: [0, 0, 0], normal: [0, 0, 1]}     # under the bed: catches what sinks into its holes
  - {type: plane, species: base, point: [-3, 0, 0], normal: [1, 0, 0]}    # back of the reservoir
  - {type: plane, species: base, point: [0, 0, 0], normal: [-1, 0, 0]}    # the gate

events:
  - name: fill_done                 # the reservoir has settled: g = 1 tilted by 28 degrees, the gate opens
    at: 7
    actions:
      - {type: set_gravity, gravity: [0.46947, 0, -0.88295]}   # (sin 28, 0, -cos 28)
      - {type: disable_wall, wall: 2}

measurements:
  - {type: largest_position, name: front, component: x}
  - {type: kinetic_energy, name: kinetic_energy}

boundaries:
  - {type: periodic, axis: y}

outputs:
  - {type: hdf5, interval: 1, contacts: false}
  - {type: measurement_series, interval: 0.5}
  - {type: energy_series, interval: 0.5}

stages:
  - type: final_state
