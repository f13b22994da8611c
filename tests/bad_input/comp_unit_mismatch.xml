<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="ENCODER" name="e"/>
    <block type="INT" name="i"><pin name="TI" from="e.N"/></block>
  </blocks>
</chart>
