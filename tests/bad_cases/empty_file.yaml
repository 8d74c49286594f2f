# An empty case file: only comments, no sections at all.
# expect: empty_file.yaml: error: a case file must be a map of sections (simulation, species, ...), got nothing
