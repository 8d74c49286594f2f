<?xml version="1.0"?>
<!-- A missing required key in a component: the plane wall has no 'normal'. -->
<!-- expect: missing_wall_normal.xml:18:5: error: missing required key 'normal' in wall 'plane' -->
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
    <item type="plane" species="glass" point="0 0 0"/>
  </walls>
</case>
