# A ',' where the case should start (found by fuzzing): yaml-cpp's LoadAll looped on it forever, eating memory.
# expect: yaml_syntax_stray_comma.yaml:3:1: error: YAML syntax error: unexpected ',' where a value should start
, simulation:
  end_time: 0.01 s
  domain: {min: [0, 0, 0], max: [0.01, 0.01, 0.01]}
