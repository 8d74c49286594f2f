<?xml version="1.0"?>
<!-- An XML syntax error: <species> is closed by </specie>. -->
<!-- expect: xml_syntax_mismatched_tag.xml:10:5: error: XML syntax error: Start-end tags mismatch -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </specie>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
