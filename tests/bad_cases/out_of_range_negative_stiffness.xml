<?xml version="1.0"?>
<!-- A value out of range: a negative normal stiffness. -->
<!-- expect: out_of_range_negative_stiffness.xml:12:59: error: 'stiffness' in normal_force 'linear_spring_dashpot' is out of range: -1000 (kg s^-2) is not > 0 -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="-1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
