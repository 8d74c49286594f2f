# Benchmark S1 (sorting study, not in BENCH.md): 512,000 spheres in random storage order of bench/BENCH.md, physics exactly as specified there (common material:
# monodisperse d = 1 mm, rho = 2500 kg/m^3, kn = 2500 N/m, gn = 5.73e-3 kg/s, kt = 2/7 kn, no tangential
# dashpot, mu = 0.5, no rolling/torsion/cohesion, dt = 1e-6 s, 10,000 steps, no output during the timed steps).
# 512,000 spheres of d = 1 mm at random positions (random storage order), solid fraction 0.20 in a fully periodic
# cube of side 110.2587 mm; velocities as in B1; no gravity; 1,000 steps. Twin: the same without sorting by cell.
# Written by bench/make_cases.py; run by bench/run_bench.py.
simulation:
  name: s1_random_order_unsorted
  end_time: 0.001 s       # 1,000 steps of 1e-6 s
  time_step: 1.0e-6 s
  domain: {min: [0, 0, 0], max: [0.110258698704, 0.110258698704, 0.110258698704]}   # solid fraction 0.20
  seed: 1
  sort_every_rebuilds: 0   # storage order as inserted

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
  - {type: energy_series, every_steps: 1000, file: energy.csv}

checkpoint: {enabled: false}   # nothing written during the timed steps

particles:
  - type: random_box
    species: grain
    count: 512000
    radius: 0.5 mm
    region: {min: [0, 0, 0], max: [0.110258698704, 0.110258698704, 0.110258698704]}
    random_velocity: 0.1 m/s
