<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="INT" name="i"><pin name="XX" value="1"/></block>
  </blocks>
</chart>
