<?xml version="1.0"?>
<!-- An unknown key with a close match deep in the tree: 'mx' for 'max' in the region of a random_box insertion. -->
<!-- expect: unknown_key_typo_nested.xml:17:9: error: unknown key 'mx' in 'region' of insertion 'random_box'; did you mean 'max'? -->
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
    <item type="random_box" species="glass" count="10" radius="0.5 mm">
      <region min="0 0 0">
        <mx>0.01 0.01 0.01</mx>
      </region>
    </item>
  </particles>
</case>
