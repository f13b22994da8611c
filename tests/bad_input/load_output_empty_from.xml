<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <output name="y" from=""/>
  </interface>
  <blocks>
    <block type="ADD" name="a"/>
  </blocks>
</chart>
