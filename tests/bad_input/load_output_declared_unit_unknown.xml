<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <output name="y" unit="furlong" from="a.Y"/>
  </interface>
  <blocks>
    <block type="ADD" name="a" group="1"/>
  </blocks>
</chart>
