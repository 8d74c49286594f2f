<?xml version="1.0"?>
<!-- An unknown stage type in the stages list: 'final_states' for 'final_state'. -->
<!-- expect: unknown_stage_type.xml:19:17: error: unknown stage type 'final_states'; did you mean 'final_state'? (valid stage types: 'cg', 'final_state') -->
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
  </particles>
  <stages>
    <item type="final_state"/>
    <item type="final_states"/>
  </stages>
</case>
