<?xml version="1.0"?>
<!-- A build-time error: the lattice spacing (1.5 mm) is smaller than the particle diameter (2 mm). -->
<!-- expect: build_lattice_spacing_too_small.xml:15:65: error: lattice spacing 0.0015 m is smaller than the largest particle diameter 0.002 m: the particles would overlap -->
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
    <item type="lattice" species="glass" radius="1 mm" spacing="1.5 mm">
      <region min="0 0 0" max="0.01 0.01 0.01"/>
    </item>
  </particles>
</case>
