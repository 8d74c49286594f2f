# A case file that is a list instead of a map of sections.
# expect: root_is_list.yaml:3:1: error: a case file must be a map of sections (simulation, species, ...), got a list
- simulation:
    end_time: 0.01 s
    domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
- species:
    - {name: glass, density: 2500 kg/m^3}
