# Benchmark B1 "cooling gas", n = 20 (8,000 particles) of bench/BENCH.md, physics exactly as specified there (common material:
# monodisperse d = 1 mm, rho = 2500 kg/m^3, kn = 2500 N/m, gn = 5.73e-3 kg/s, kt = 2/7 kn, no tangential
# dashpot, mu = 0.5, no rolling/torsion/cohesion, dt = 1e-6 s, 10,000 steps, no output during the timed steps).
# Simple cubic lattice, spacing a = 1.094 d (solid fraction 0.40), fully periodic cube of side n a; velocity
# components uniform in [-0.1, 0.1] m/s with zero mean; no gravity. Reference KE(end)/KE(0) = 0.171 (translational).
# Written by bench/make_cases.py; run by bench/run_bench.py.
simulation:
  name: b1_n20_general
  end_time: 0.01 s        # 10,000 steps of 1e-6 s
  time_step: 1.0e-6 s
  domain: {min: [0, 0, 0], max: [0.02188, 0.02188, 0.02188]}   # n a = 20 * 1.094 mm
  seed: 1
  contact_kernel: general   # every slot read per contact, no compiled kernel

species:
  - {name: grain, density: 2500 kg/m^3}

contact_laws:
  - species: [grain, grain]
    normal: {type: linear_spring_dashpot, stiffness: 2500 N/m, damping: 5.73e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 714.3 N/m, friction: 0.5}

boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}

outputs:
  # Two rows: the kinetic energy at the first and at the last step (the physics cross-check).
  - {type: energy_series, every_steps: 10000, file: energy.csv}

checkpoint: {enabled: false}   # nothing written during the timed steps

particles:
  - type: lattice
    species: grain
    radius: 0.5 mm
    spacing: 1.094 mm
    region: {min: [0, 0, 0], max: [0.02188, 0.02188, 0.02188]}
    random_velocity: 0.1 m/s
