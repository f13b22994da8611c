<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="INT" name="i"><pin name="TI" value="3rad/s"/></block>
  </blocks>
</chart>
