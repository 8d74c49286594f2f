<?xml version="1.0"?>
<!-- A duplicate key: the <domain> element is repeated inside <simulation>. -->
<!-- expect: duplicate_element.xml:7:5: error: duplicate key 'domain' in 'simulation' (first given at 6:5) -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
    <domain min="0 0 0" max="0.02 0.02 0.02"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
