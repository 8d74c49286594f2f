<?xml version="1.0"?>
<!-- A build-time error: glass particles can touch the steel floor, but no law covers (glass, steel). -->
<!-- expect: build_missing_contact_law.xml:13:5: error: no contact law for species (glass, steel), which can touch -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
    <item name="steel" density="7800 kg/m^3"/>
  </species>
  <contact_laws>
    <item species="glass glass">
      <normal type="linear_spring_dashpot" stiffness="1000 N/m"/>
    </item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
  <walls>
    <item type="plane" species="steel" point="0 0 0" normal="0 0 1"/>
  </walls>
</case>
