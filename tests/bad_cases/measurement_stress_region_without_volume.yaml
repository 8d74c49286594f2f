# A stress is divided by its region's volume, which must be exact: an oblique half-space has only a Monte Carlo
# estimate, refused when the measurement is built.
# expect: measurement_stress_region_without_volume.yaml:16:5: error: a stress needs the exact volume of its region, and this 'half_space' region has only a Monte Carlo estimate
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, radius: 1 mm, position: [0.005, 0.005, 0.004]}
measurements:
  - name: bottom
    type: stress
    region: {type: half_space, point: [0, 0, 0.005], normal: [1, 0, -1]}
    component: zz
