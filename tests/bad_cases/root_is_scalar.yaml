# A case file that is a plain scalar instead of a map of sections.
# expect: root_is_scalar.yaml:3:1: error: a case file must be a map of sections (simulation, species, ...), got 'just some text'
just some text
