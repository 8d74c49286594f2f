<?xml version="1.0"?>
<!-- A wrong type: a true/false key given 'maybe'. -->
<!-- expect: wrong_type_bool_maybe.xml:18:29: error: 'walls' in output 'vtk' must be true or false, got 'maybe' -->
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
  <outputs>
    <item type="vtk" walls="maybe"/>
  </outputs>
</case>
