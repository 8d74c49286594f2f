<?xml version="1.0"?>
<!-- Several independent errors in one file: all of them must be reported together, in one pass. -->
<!-- expect: many_errors_reported_together.xml:11:25: error: 'end_time' in 'simulation' is out of range: -1 (s) is not > 0 -->
<!-- expect: many_errors_reported_together.xml:11:40: error: 'gravity' in 'simulation' must have 3 components, got 2 -->
<!-- expect: many_errors_reported_together.xml:15:46: error: unknown key 'colour' in species[0]; valid keys: 'name', 'density' -->
<!-- expect: many_errors_reported_together.xml:18:48: error: unknown key 'stifness' in normal_force 'linear_spring_dashpot'; did you mean 'stiffness'? -->
<!-- expect: many_errors_reported_together.xml:21:79: error: 'radius' in insertion 'particle': the unit of '2 kg' is kg, but 'radius' expects m -->
<!-- expect: many_errors_reported_together.xml:24:17: error: unknown wall type 'plan'; did you mean 'plane'? (valid wall types: 'axisymmetric', 'cylinder', 'intersection', 'mesh', 'plane', 'polygon') -->
<!-- expect: many_errors_reported_together.xml:21:36: error: 'species' refers to undefined species 'glas'; did you mean 'glass'? (defined species: 'glass') -->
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
