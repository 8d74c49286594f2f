<?xml version="1.0"?>
<!-- A wrong type: a 3-vector given with only 2 components ('gravity'). -->
<!-- expect: wrong_type_vector_two_components.xml:5:42: error: 'gravity' in 'simulation' must have 3 components, got 2 -->
<case>
  <simulation end_time="0.01 s" gravity="0 -9.81">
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
