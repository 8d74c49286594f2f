<?xml version="1.0"?>
<!-- A duplicate key: 'end_time' is given both as an attribute and as a child element of <simulation>. -->
<!-- expect: duplicate_attribute_and_element.xml:6:5: error: duplicate key 'end_time' in 'simulation' (first given at 5:15) -->
<case>
  <simulation end_time="0.01 s">
    <end_time>0.02 s</end_time>
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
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
