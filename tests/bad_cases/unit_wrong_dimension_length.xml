<?xml version="1.0"?>
<!-- A unit of the wrong dimension: an angle ('25 deg') given for a length (a particle radius). -->
<!-- expect: unit_wrong_dimension_length.xml:15:80: error: 'radius' in insertion 'particle': the unit of '25 deg' is rad, but 'radius' expects m -->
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
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="25 deg"/>
  </particles>
</case>
