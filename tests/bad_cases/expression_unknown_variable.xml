<?xml version="1.0"?>
<!-- A malformed expression in a time-varying wall velocity: 'x' is not a variable (only t is). -->
<!-- expect: expression_unknown_variable.xml:20:15: error: 'velocity' in wall 'plane': malformed expression '0.1*sin(2*pi*x)': Unexpected token "x" -->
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
        <item>0.1*sin(2*pi*x)</item>
        <item>0</item>
        <item>0</item>
      </velocity>
    </item>
  </walls>
</case>
