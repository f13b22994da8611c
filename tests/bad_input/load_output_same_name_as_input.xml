<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <input name="y"/>
    <output name="y" from="a.Y"/>
  </interface>
  <blocks>
    <block type="ADD" name="a"/>
  </blocks>
</chart>
