<?xml version="1.0"?>
<!-- An XML case file whose <case> root holds only text instead of sections. -->
<!-- expect: root_is_scalar.xml:4:7: error: a case file must be a map of sections (simulation, species, ...), got 'just some text' -->
<case>just some text</case>
