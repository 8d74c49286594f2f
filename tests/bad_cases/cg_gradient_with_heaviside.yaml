# The shear rate needs the kernel's gradient, and a Heaviside kernel has none.
# expect: cg_gradient_with_heaviside.yaml:22:13: error: the field 'shear_rate' needs the kernel's gradient, and the heaviside kernel has none (it is a step): us
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}

species:
  - {name: glass, density: 2500 kg/m^3}

contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}

particles:
  - {type: particle, species: glass, position: [0.005, 0.005, 0.005], radius: 1 mm}

stages:
  - type: cg
    average: xy
    points: [10]
    kernel: heaviside
    width: 1 mm
    fields: [density, shear_rate]
