<?xml version="1.0"?>
<!-- Text inside an element that also has attributes: it is neither a key nor a value and must not be silently dropped. -->
<!-- expect: xml_stray_text_ignored.xml:10:24: error:  -->
<!-- expect: '2500 kg/m^3' -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass">2500 kg/m^3<density>2600 kg/m^3</density></item>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
