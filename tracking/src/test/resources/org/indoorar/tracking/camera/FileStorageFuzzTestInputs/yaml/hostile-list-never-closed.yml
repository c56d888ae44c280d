%YAML:1.0
some_list: [ 1,
  2,
  3,
  4,
