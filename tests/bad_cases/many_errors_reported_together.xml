<?xml version="1.0"?>
<!-- Several independent errors in one file: all of them must be reported together, in one pass. -->
<!-- expect: TODO -->
<!-- expect: TODO -->
<!-- expect: TODO -->
<!-- expect: TODO -->
<!-- expect: TODO -->
<!-- expect: TODO -->
<!-- expect: TODO -->
<case>
  <simulation end_time="-1 s" gravity="0 0">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3" colour="green"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stifness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glas" position="0.005 0.005 0.005" radius="2 kg"/>
  </particles>
  <walls>
    <item type="plan" species="glass" point="0 0 0" normal="0 0 1"/>
  </walls>
</case>
