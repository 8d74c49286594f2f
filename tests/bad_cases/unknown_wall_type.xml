<?xml version="1.0"?>
<!-- An unknown component type: wall type 'plain' for 'plane'; the message lists the valid wall types. -->
<!-- expect: unknown_wall_type.xml:18:17: error: unknown wall type 'plain'; did you mean 'plane'? (valid wall types: 'axisymmetric', 'cylinder', 'intersection', 'mesh', 'plane', 'polygon') -->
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
    <item type="plain" species="glass" point="0 0 0" normal="0 0 1"/>
  </walls>
</case>
