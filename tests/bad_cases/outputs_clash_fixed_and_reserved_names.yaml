# Two vtk outputs would both write particles.pvd and particles_*.vtu; a file name the run folder keeps
# for itself (summary.json) is refused too.
# expect: outputs_clash_fixed_and_reserved_names.yaml:16:5: error: outputs[1] ('vtk') would write 'particles.pvd', as outputs[0] ('vtk') at line 15 does; merge them: one such output per case, its keys choose what it writes
# expect: outputs_clash_fixed_and_reserved_names.yaml:17:5: error: outputs[2] ('particle_trace') would write 'summary.json', which the run folder keeps for itself; choose another file name
simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.04, 0.04, 0.04]}
species:
  - {name: glass, density: 2500 kg/m^3}
contact_laws:
  - normal: {type: linear_spring_dashpot, stiffness: 1000 N/m}
particles:
  - {type: particle, species: glass, position: [0.02, 0.02, 0.02], radius: 1 mm}
outputs:
  - {type: vtk, interval: 1 ms}
  - {type: vtk, interval: 2 ms, walls: false}
  - {type: particle_trace, file: summary.json}
