<?xml version="1.0"?>
<!-- A missing required key: the simulation has no 'end_time'. -->
<!-- expect: missing_end_time.xml:5:3: error: missing required key 'end_time' in 'simulation' -->
<case>
  <simulation gravity="0 0 -9.81">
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
