<?xml version="1.0"?>
<!-- Issue 10.1: an empty species list in an insertion crashed check and run (segmentation fault). -->
<!-- expect: insertion_species_empty_list.xml:15:35: error: 'species' in insertion 'lattice' must name at least one species, got an empty list -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.04 0.04 0.04"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="lattice" species="" spacing="2 mm" radius="1 mm">
      <region min="0 0 0" max="0.04 0.04 0.04"/>
    </item>
  </particles>
</case>
