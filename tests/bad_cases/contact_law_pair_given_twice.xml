<?xml version="1.0"?>
<!-- The same species pair has two contact laws. -->
<!-- expect: contact_law_pair_given_twice.xml:13:20: error: the contact law for (glass, glass) is given twice (first at line 12) -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </species>
  <contact_laws>
    <item species="glass glass"><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
    <item species="glass glass"><normal type="linear_spring_dashpot" stiffness="2000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
