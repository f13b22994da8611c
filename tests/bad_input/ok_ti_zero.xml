<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <output name="y" from="i.Y"/>
  </interface>
  <blocks>
    <block type="INT" name="i"><pin name="X" value="1"/><pin name="TI" value="0"/></block>
  </blocks>
</chart>
