<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <output name="y" from="ramp.Y"/>
  </interface>
  <blocks>
    <block type="INT" name="ramp"><pin name="X" value="1"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
