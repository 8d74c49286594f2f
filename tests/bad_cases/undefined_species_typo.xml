<?xml version="1.0"?>
<!-- A reference to an undefined species, with a suggestion for the typo 'glas'. -->
<!-- expect: undefined_species_typo.xml:16:36: error: 'species' refers to undefined species 'glas'; did you mean 'glass'? (defined species: 'glass', 'steel') -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
    <item name="steel" density="7800 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stiffness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glas" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
