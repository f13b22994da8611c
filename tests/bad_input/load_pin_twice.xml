<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="ADD" name="a">
      <pin name="X1" value="1"/>
      <pin name="X1" value="2"/>
    </block>
  </blocks>
</chart>
