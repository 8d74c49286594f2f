<?xml version="1.0"?>
<!-- A build-time error: two single-particle insertions overlap (centres 1 mm apart, radii 1 mm). -->
<!-- expect: build_overlapping_particles.xml:16:5: error: particles overlap at the start: -->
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
    <item type="particle" species="glass" position="0.006 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
