<?xml version="1.0"?>
<!-- A wrong type: a map where a number is expected ('density'). -->
<!-- expect: wrong_type_map_for_number.xml:10:7: error: 'density' in species[0] must be a number, got a map -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass">
      <density value="2500" unit="kg/m^3"/>
    </item>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
