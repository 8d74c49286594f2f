# Benchmark B1 "cooling gas" of bench/BENCH.md, n = 20 (8,000 particles), physics exactly as
# specified there: monodisperse d = 1 mm, rho = 2500 kg/m^3, kn = 2500 N/m, gn = 5.73e-3 kg/s,
# kt = 2/7 kn, mu = 0.5, dt = 1e-6 s, simple cubic lattice a = 1.094 d in a fully periodic cube of side
# n*a, velocity components uniform in [-0.1, 0.1] m/s with zero mean, no gravity, 10,000 steps.
# Reference: KE(end)/KE(0) = 0.171 for MercuryDPM and LIGGGHTS.
simulation:
  name: bench_b1
  end_time: 0.01 s        # 10,000 steps of 1e-6 s
  time_step: 1.0e-6 s
  domain: {min: [0, 0, 0], max: [0.02188, 0.02188, 0.02188]}   # n*a = 20 * 1.094 mm
  seed: 1

species:
  - {name: grain, density: 2500 kg/m^3}

contact_laws:
  - species: [grain, grain]
    normal: {type: linear_spring_dashpot, stiffness: 2500 N/m, damping: 5.73e-3 kg/s}
    tangential: {type: linear_coulomb, stiffness: 714.3 N/m, friction: 0.5}

particles:
  - type: lattice
    species: grain
    radius: 0.5 mm
    spacing: 1.094 mm
    region: {min: [0, 0, 0], max: [0.02188, 0.02188, 0.02188]}
    random_velocity: 0.1 m/s

boundaries:
  - {type: periodic, axis: x}
  - {type: periodic, axis: y}
  - {type: periodic, axis: z}

stages:
  - type: final_state
