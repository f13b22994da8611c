<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="MUL" name="a"><pin name="X1" value="3ms"/></block>
  </blocks>
</chart>
