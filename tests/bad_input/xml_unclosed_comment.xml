<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <!-- a comment that never ends
    <block type="ADD" name="a"/>
  </blocks>
</chart>
