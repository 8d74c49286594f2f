<?xml version="1.0"?>
<!-- A component without 'type': the wall cannot be identified; the message lists the valid wall types. -->
<!-- expect: missing_component_type.xml:18:5: error: missing key 'type' for a wall in walls[0]; valid wall types: 'axisymmetric', 'cylinder', 'intersection', 'mesh', 'plane', 'polygon' -->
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
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
  <walls>
    <item species="glass" point="0 0 0" normal="0 0 1"/>
  </walls>
</case>
