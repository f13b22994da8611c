<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="J" type="LREAL" value="-0.0112" unit="kg·m²"/>
  </parameters>
  <blocks>
    <block type="MECH_RIGID" name="shaft"><pin name="J" param="J"/></block>
  </blocks>
</chart>
