<?xml version="1.0"?>
<!-- An unknown unit: '2 mmm' for a particle radius. -->
<!-- expect: unit_unknown.xml:15:80: error: 'radius' in insertion 'particle': unknown unit 'mmm'; did you mean 'mm'? -->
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
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="2 mmm"/>
  </particles>
</case>
