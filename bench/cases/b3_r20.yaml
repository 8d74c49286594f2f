# Benchmark B3 "polydisperse gas", size ratio r = 20 of bench/BENCH.md, physics exactly as specified there (common material:
# monodisperse d = 1 mm, rho = 2500 kg/m^3, kn = 2500 N/m, gn = 5.73e-3 kg/s, kt = 2/7 kn, no tangential
# dashpot, mu = 0.5, no rolling/torsion/cohesion, dt = 1e-6 s, 10,000 steps, no output during the timed steps).
# 8,000 spheres of d = 1 mm and round(8000/r^3) = 1 of d = 20 mm, same material; total solid fraction 0.30 in a
# fully periodic cube of side ((8000 + 1 r^3) pi/6 mm^3 / 0.30)^(1/3) = 30.33885 mm; random positions
# without overlap (large first); velocities as in B1; no gravity.
# Written by bench/make_cases.py; run by bench/run_bench.py.
simulation:
  name: b3_r20
  end_time: 0.01 s        # 10,000 steps of 1e-6 s
  time_step: 1.0e-6 s
  domain: {min: [0, 0, 0], max: [0.0303388501399, 0.0303388501399, 0.0303388501399]}   # solid fraction 0.30
  seed: 1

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
  - type: random_box
    species: grain
    count: 1
    radius: 10 mm
    region: {min: [0, 0, 0], max: [0.0303388501399, 0.0303388501399, 0.0303388501399]}
    random_velocity: 0.1 m/s
  - type: random_box
    species: grain
    count: 8000
    radius: 0.5 mm
    region: {min: [0, 0, 0], max: [0.0303388501399, 0.0303388501399, 0.0303388501399]}
    random_velocity: 0.1 m/s
    max_attempts: 1000000   # random sequential addition slows down towards 0.30 at r = 1
