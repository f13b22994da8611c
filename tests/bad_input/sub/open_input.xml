<chart name="open_input" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="u"/></interface>
  <blocks>
    <block type="ADD" name="a"><pin name="X1" input="u"/></block>
  </blocks>
</chart>
