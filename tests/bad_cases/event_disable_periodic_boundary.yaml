# A periodic boundary cannot be disabled by an event: particles near one face touch the images of those near
# the other, and a face closing mid-run would cut those contacts with particles beyond it.
# expect: event_disable_periodic_boundary.yaml:18:50: error: boundaries[0] ('periodic') cannot be switched
simulation:
  end_time: 0.01 s
  domain: {min: [-1, -1, -1], max: [1, 1, 1]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0, 0, 0], radius: 1 mm}
boundaries:
  - {type: periodic, axis: x}
events:
  - name: close
    at: 0.005 s
    actions: [{type: disable_boundary, boundary: 0}]
