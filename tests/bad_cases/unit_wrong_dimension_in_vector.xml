<?xml version="1.0"?>
<!-- A unit of the wrong dimension inside a vector attribute: a time unit on the y component of a position. -->
<!-- expect: unit_wrong_dimension_in_vector.xml:15:57: error: 'position' in insertion 'particle': the unit of '5s' is s, but 'position' expects m -->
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
    <item type="particle" species="glass" position="5mm 5s 5mm" radius="1 mm"/>
  </particles>
</case>
