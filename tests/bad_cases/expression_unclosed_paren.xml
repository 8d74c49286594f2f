<?xml version="1.0"?>
<!-- A malformed expression in a time-varying wall velocity: the parenthesis of min( is never closed. -->
<!-- expect: expression_unclosed_paren.xml:22:15: error: 'velocity' in wall 'plane': malformed expression '2*pi*min(t/0.1': Missing parenthesis -->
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
    <item type="plane" species="glass" point="0 0 0" normal="0 0 1">
      <velocity>
        <item>0</item>
        <item>0</item>
        <item>2*pi*min(t/0.1</item>
      </velocity>
    </item>
  </walls>
</case>
