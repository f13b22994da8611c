<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="ADD" name="a"><pin name="X1" from="a.Y" feedback="yes"/></block>
  </blocks>
</chart>
