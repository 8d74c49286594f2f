<?xml version="1.0"?>
<!-- The XML twin of settling.yaml: the same tree, spelled in XML (see library/params/xml_reader.cpp). -->
<case>
  <simulation name="settling" end_time="0.15 s" gravity="0 0 -9.81" seed="7">
    <domain min="0 0 0" max="0.03 0.03 0.06"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
    <item name="steel" density="7800 kg/m^3"/>
  </species>
  <contact_laws>
    <item species="glass glass">
      <normal type="linear_spring_dashpot" stiffness="1000 N/m" damping="2e-3 kg/s"/>
      <tangential type="linear_coulomb" stiffness="285.7 N/m" friction="0.5"/>
    </item>
    <item species="glass steel">
      <normal type="linear_spring_dashpot" stiffness="1000 N/m" damping="2e-3 kg/s"/>
      <tangential type="linear_coulomb" stiffness="285.7 N/m" friction="0.4"/>
    </item>
  </contact_laws>
  <particles>
    <item type="random_box" species="glass" count="1000">
      <radius type="uniform" min="0.8 mm" max="1.2 mm"/>
      <region min="0 0 0.002" max="0.03 0.03 0.05"/>
    </item>
  </particles>
  <walls>
    <item type="plane" species="steel" point="0 0 0" normal="0 0 1"/>
    <item type="plane" species="steel" point="0 0 0" normal="1 0 0"/>
    <item type="plane" species="steel" point="0.03 0 0" normal="-1 0 0"/>
    <item type="plane" species="steel" point="0 0 0" normal="0 1 0"/>
    <item type="plane" species="steel" point="0 0.03 0" normal="0 -1 0"/>
  </walls>
  <outputs>
    <item type="vtk" interval="0.005 s"/>
  </outputs>
  <stages>
    <item type="final_state"/>
  </stages>
</case>
