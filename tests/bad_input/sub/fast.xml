<chart name="fast" baseClock="125us">
  <runtimeGroups><group number="1" sampling="250us"/></runtimeGroups>
  <blocks>
    <block type="ADD" name="a"/>
  </blocks>
</chart>
