<?xml version="1.0"?>
<!-- An XML case file whose <case> root is empty. -->
<!-- expect: empty_case.xml:4:1: error: missing required key 'simulation' in the case -->
<case/>
