<?xml version="1.0"?>
<!-- A wrong type: text where a number is expected ('end_time="soon"'). -->
<!-- expect: wrong_type_text_for_number.xml:5:25: error: 'end_time' in 'simulation': expected a number, got 'soon' -->
<case>
  <simulation end_time="soon">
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
