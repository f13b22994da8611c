<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="ADD" name="a" seq="1"/>
    <block type="ADD" name="b" seq="1"/>
  </blocks>
</chart>
