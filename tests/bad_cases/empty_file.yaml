# An empty case file: only comments, no sections at all.
# expect: empty_file.yaml: error: the case file is empty
