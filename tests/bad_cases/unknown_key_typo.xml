<?xml version="1.0"?>
<!-- An unknown key with a close match: 'stifness' for 'stiffness' in a contact-law slot. -->
<!-- expect: unknown_key_typo.xml:12:48: error: unknown key 'stifness' in normal_force 'linear_spring_dashpot'; did you mean 'stiffness'? -->
<case>
  <simulation end_time="0.01 s">
    <domain min="0 0 0" max="0.01 0.01 0.01"/>
  </simulation>
  <species>
    <item name="glass" density="2500 kg/m^3"/>
  </species>
  <contact_laws>
    <item><normal type="linear_spring_dashpot" stifness="1000 N/m"/></item>
  </contact_laws>
  <particles>
    <item type="particle" species="glass" position="0.005 0.005 0.005" radius="1 mm"/>
  </particles>
</case>
