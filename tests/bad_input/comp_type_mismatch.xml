<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="INT" name="i"/>
    <block type="ADD" name="a"><pin name="X1" from="i.QU"/></block>
  </blocks>
</chart>
