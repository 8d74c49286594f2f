<?xml version="1.0"?>
<!-- A unit of the wrong dimension: a length ('2 mm') given for a density. -->
<!-- expect: unit_wrong_dimension_density.xml:9:33: error: 'density' in species[0]: the unit of '2 mm' is m, but 'density' expects kg m^-3 -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2 mm"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
