<?xml version="1.0"?>
<!-- A value out of range: a random_box insertion of 0 particles. -->
<!-- expect: out_of_range_count_zero.xml:15:52: error: 'count' in insertion 'random_box' is out of range: 0 is not >= 1 -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="random_box" species="glass" count="0" radius="0.5 mm">
      <region min="0 0 0" max="0.01 0.01 0.01"/>
    </item>
  </particles>
</case>
