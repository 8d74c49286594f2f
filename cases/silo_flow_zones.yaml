# Coarse-graining of silo flow zones: application S10 of the MercuryDPM applications paper (Weinhart et al. 2017,
# Part B, §5.1 and Fig. 5.1, after Weinhart et al., Powder Technol. 293 (2016) 138-148), at reduced size. A
# quasi-two-dimensional flat-bottomed silo, periodic in depth (y), is filled, settles, and is opened by an event:
# the orifice plate (walls[2]) is disabled once the bed is at rest (kinetic energy below 1e-6 J, checked every 100
# steps, not before 0.15 s). The grains drain through a slot 30 mm = 10 d wide into a delete_box below. Three `cg`
# stages average the flow over y and over a window of steady discharge (0.5-1.0 s) on an XZ grid, with Gaussian
# kernels of width 0.5 d, 1 d and 2 d: velocity, velocity gradient, shear rate, volume fraction, density
# (docs/coarse-graining.md). The time-averaged velocity shows the paper's three dense flow regimes: (i) a stagnant
# zone on the base at both side walls, (ii) shear bands rising from the orifice's edges and moving outward with
# height, (iii) a fast core above the orifice; the normalised shear s = dv_z/dx / max_x |dv_z/dx| (per height)
# picks out the bands, and a Gaussian fit of s(x) gives their centre x_c(z) and width w(z). The check, with the
# paper's findings as criteria and the figures: validation/checks/silo_flow_zones.py (long tier).
#
# Parameters, from the source's driver (Drivers/USER/Behzad/SiloBehzad.cpp + SiloBehzadCG.cpp, as transcribed in
# the design notes' S10, APPLICATIONS.md; the driver itself is not copied): r = 1.5 mm; Hertz-Mindlin with rolling
# friction, rho = 950 kg/m^3, nu = 0.4, e = 1e-4 (the driver's: a nearly critically damped contact), sliding
# friction 0.577 between grains and 0.5 with the walls, rolling friction 0.1 (the driver's second option, 0 or 0.1);
# the orifice +-10 r; depth +-5 r, periodic. Where this case differs, and why:
# - G cut from 1e8 to 1e6 Pa (E = 2 G (1 + nu) = 2.8 MPa), as the notes propose, and dt = 1.4e-5 s given: t_c =
#   3.5e-4 s at the design speed 0.5 m/s (v_max at the outlet is 0.42-0.65 m/s; impacts in the dense bed are far
#   slower), dt = t_c/25. The overlap under the bed's weight (Janssen pressure ~1 kPa at the base, ~10 mN per
#   contact) is ~1% of d. The driver's dt is 1.4e-6 s at G = 1e8.
# - Radii uniform in 1.35-1.65 mm (mean 1.5 mm, +-10%) instead of the driver's size list: a spread that keeps the
#   bed from crystallising on the flat base and walls.
# - The rolling resistance is a spring-dashpot-slider (k_r = 200 N/m, about 2/5 of the Hertz normal stiffness at
#   the base's overlaps, damping 0.03 kg/s, about 2/5 of the normal damping), limited by mu_r |F_n|.
# - Size (reduced): x in +-70 mm (+-46.7 r, W = 46.7 d), the orifice +-15 mm = +-10 r (D = 10 d), a settled bed
#   ~170 mm high (113 r), depth 15 mm (5 d): 15,120 grains. The notes propose x +-30 r with the orifice +-6 r
#   (D = 6 d); run first, that silo (9,720 grains, 1.25 s, 7 min CPU) had the zones but bands only 2.5-4 d wide
#   within 4 d of the centre line: the 2 d kernel moved their fitted centres out by 20-26% (from the two bands'
#   overlap), so the width criterion could not be tested. The bands' widths in d scale with the orifice in d, so the
#   driver's orifice is kept, and the silo is as wide as the driver's (W/D = 4.7 against 5) so that the stagnant
#   zone still reaches 2-3 D up the walls. Without rolling friction (the driver's other option; run with e = 0.1)
#   the stagnant zone of the +-30 r silo only reached 18 mm (6 d) up the walls, and the bands ran into the walls
#   at z ~ 35 mm.
# - Filling: an FCC lattice (spacing 3.4 mm) with random radii and velocities that collapses into a bed and settles
#   in ~0.29 s, instead of pouring from above and cutting at z_max: a fill is not what is measured here, and a pour
#   of ~0.3 s would double the cost of the settling.
# - CG: Gaussian kernels (the driver's is a Heaviside ball of 3 mm = 1 d, which has no gradient: the velocity
#   gradient needs a differentiable kernel), three widths instead of one, on a 140 x 72 grid over x in +-70 mm,
#   z in 0-108 mm (1 mm x 1.5 mm cells: the 0.5 d kernel, 1.5 mm, is resolved), sampled every 5 ms.
# - The discharge rate: the measurement 'in_silo' (the mass above the base, measurements.csv; the check fits its
#   slope) and 'discharge' (mass_flux through a plane 3 mm below the orifice).
#
# Measured (this case as committed, by validation/checks/silo_flow_zones.py, whose table goes to results/summary.md):
# the event fired at t = 0.288 s (step 20,600), the first grains crossed the plane below at 0.305 s; from 0.5 to
# 1.0 s the mass in the silo fell steadily by 47 g, 94.8 g/s (95.5 and 96.8 g/s in the two halves: steady to 2%),
# 6.3 kg/s per metre of depth. v_max = 0.65 m/s at the outlet. Time-averaged zones (1 d field): stagnant
# (|v| < 1% v_max) on the base from the walls to 9 mm short of the orifice's edges and up the walls to z = 107 /
# 85 mm (left / right); the core (|v| > 50% v_max) within |x| <= 12.5 mm, up to 23 mm (7.7 d) above the orifice;
# two bands of s > 0.5 between them at every height. From z = D = 30 mm to the stagnant zone's top (85 mm) the
# fitted band centres move out from |x_c| = 21 to 31 mm (left) and 22 to 41 mm (right), widths w (Gaussian
# standard deviation) 3.2-4.4 d (left) and 3.8-6.5 d (right). The CG width matters more than the paper's finding
# allows: between the 0.5 d and 2 d kernels x_c changes by up to 5% (left) and 13% (right), w by up to 19% and 24%
# (criterion: < 10%; the check fails there; why: validation/README.md, "Silo flow zones").
#
# Size and cost: REDUCED. 15,120 grains (10,489 left at the end), 1.0 s, 71,429 steps, 9.7e8 particle-steps:
# 10 min 19 s wall for the run on this shared 2-core machine (1.57e6 particle-steps/s), 8 min 47 s CPU for the
# whole check (`time`); the three cg stages take ~35 s of it (timed with `dpmapp cg --from` on 4 snapshots).
# Each step in which the delete_box removes a grain rebuilds the neighbour list: 4,631 deletions, 4,808 rebuilds
# (summary.json), one every 15 steps, against one every ~100 in the settled bed.
# The notes' size, x +-30 r with the orifice +-6 r (9,720 grains, 1.25 s): 7 min CPU. The full size, the driver's
# ~33,000 grains (x +-50 r, z up to 200 r) with G = 1e8 Pa (dt = 1.4e-6 s) for 10 s: 7.1e6 steps, 2.4e11
# particle-steps, ~42 h on one core at this rate (the engine runs on one MPI rank for now); this geometry with
# G = 1e8 (t_c ~ G^-2/5: dt ~2.2e-6 s, 6.3 times the steps): 8.8 min CPU x 6.3, about 1 h.
simulation:
  name: silo_flow_zones
  end_time: 1.0 s
  time_step: 1.4e-5 s               # t_c/25 at 0.5 m/s (see the header)
  domain: {min: [-0.071, 0, -0.04], max: [0.071, 0.015, 0.23]}
  gravity: [0, 0, -9.81]
  neighbour_skin: 1 mm              # settled bed, 5,000 steps: the default (d/10) rebuilds the list every 29
                                    # steps, 1 mm every 104, 1.4 times faster (summary.json cost.neighbour_list)
  seed: 5

species:
  - {name: grain, density: 950 kg/m^3, youngs_modulus: 2.8e6 Pa, poisson_ratio: 0.4}
  - {name: wall, density: 950 kg/m^3, youngs_modulus: 2.8e6 Pa, poisson_ratio: 0.4}

contact_laws:
  - species: [grain, grain]
    normal: {type: hertz, restitution: 1e-4, design_speed: 0.5 m/s}
    tangential: {type: mindlin, friction: 0.577}
    rolling: {type: spring_dashpot_slider, stiffness: 200 N/m, damping: 0.03 kg/s, friction: 0.1}
  - species: [grain, wall]
    normal: {type: hertz, restitution: 1e-4, design_speed: 0.5 m/s}
    tangential: {type: mindlin, friction: 0.5}
    rolling: {type: spring_dashpot_slider, stiffness: 200 N/m, damping: 0.03 kg/s, friction: 0.1}

particles:
  # FCC sites 3.4 mm apart filling the silo to z = 0.22 m: 15,120 grains, ~0.52 solid fraction, which collapse
  # to ~0.6 (a bed ~170 mm high) and settle
  - type: lattice
    species: grain
    arrangement: fcc
    spacing: 3.4 mm
    radius: {type: uniform, min: 1.35 mm, max: 1.65 mm}
    region: {min: [-0.0695, 0, 0.0017], max: [0.0695, 0.015, 0.22]}
    random_velocity: 0.05 m/s

walls:
  # five walls (each is tested against every grain): two side planes and the base in three polygons spanning
  # exactly the periodic depth
  - {type: plane, species: wall, point: [-0.07, 0, 0], normal: [1, 0, 0]}        # left side wall
  - {type: plane, species: wall, point: [0.07, 0, 0], normal: [-1, 0, 0]}        # right side wall
  # walls[2]: the orifice plate, |x| < 15 mm, removed by the event 'open'
  - {type: polygon, species: wall, corners: [[-0.015, 0, 0], [0.015, 0, 0], [0.015, 0.015, 0], [-0.015, 0.015, 0]]}
  - {type: polygon, species: wall, corners: [[-0.07, 0, 0], [-0.015, 0, 0], [-0.015, 0.015, 0], [-0.07, 0.015, 0]]}
  - {type: polygon, species: wall, corners: [[0.015, 0, 0], [0.07, 0, 0], [0.07, 0.015, 0], [0.015, 0.015, 0]]}

boundaries:
  - {type: periodic, axis: y}
  - {type: delete_box, region: {min: [-1, -1, -1], max: [1, 1, -0.03]}}

measurements:
  - {name: ke, type: kinetic_energy}
  - {name: in_silo, type: mass, region: {min: [-0.071, -1, 0], max: [0.071, 1, 0.23]}}
  - {name: discharge, type: mass_flux, point: [0, 0, -0.003], normal: [0, 0, -1]}   # downward positive

events:
  - name: open
    when: "ke < 1e-6 && t > 0.15"
    check_every: 100
    actions: [{type: disable_wall, wall: 2}]

outputs:
  - {type: measurement_series, interval: 5 ms}          # measurements.csv: the series' one reader of the mass_flux
  - {type: hdf5, interval: 0.25 s, contacts: false}     # snapshots for the check's figure

stages:
  # The steady window: 0.5-1.0 s, from ~0.2 s after the orifice opens (~0.29 s); one stage per CG width
  - {type: cg, file: cg_w05, kernel: gaussian, width_in_diameters: 0.5, average: y, points: [140, 72],
     min: [-0.07, 0, 0], max: [0.07, 0.015, 0.108], mode: average, start: 0.5 s, end: 1.0 s, interval: 5 ms,
     fields: [volume_fraction, density, velocity, velocity_gradient, shear_rate]}
  - {type: cg, file: cg_w1, kernel: gaussian, width_in_diameters: 1, average: y, points: [140, 72],
     min: [-0.07, 0, 0], max: [0.07, 0.015, 0.108], mode: average, start: 0.5 s, end: 1.0 s, interval: 5 ms,
     fields: [volume_fraction, density, velocity, velocity_gradient, shear_rate]}
  - {type: cg, file: cg_w2, kernel: gaussian, width_in_diameters: 2, average: y, points: [140, 72],
     min: [-0.07, 0, 0], max: [0.07, 0.015, 0.108], mode: average, start: 0.5 s, end: 1.0 s, interval: 5 ms,
     fields: [volume_fraction, density, velocity, velocity_gradient, shear_rate]}
