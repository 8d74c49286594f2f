<?xml version="1.0"?>
<!-- A species defined twice: two species items with the name 'glass'. -->
<!-- expect: species_defined_twice.xml:10:17: error: species 'glass' is defined twice (first at line 9) -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
    <item name="glass" density="2600 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
