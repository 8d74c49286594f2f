<?xml version="1.0"?>
<!-- An unknown key with no close match: the message lists the valid keys of a species. -->
<!-- expect: unknown_key_no_match.xml:9:46: error: unknown key 'colour' in species[0]; valid keys: 'name', 'density' -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3" colour="green"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
