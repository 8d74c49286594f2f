<?xml version="1.0"?>
<!-- An XML case file whose root element is not <case>. -->
<!-- expect: root_not_case.xml:4:1: error: the root element must be <case>, not <simulation> -->
<simulation end_time="0.01 s">
  <domain min="0 0 0" max="0.01 0.01 0.01"/>
</simulation>
