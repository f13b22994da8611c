<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="MECH_RIGID" name="shaft"><pin name="J" value="-0.01"/></block>
  </blocks>
</chart>
