<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="INT" name="i"><pin name="X" value="1"/><pin name="TI" value="-1ms"/></block>
  </blocks>
</chart>
