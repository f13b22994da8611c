<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <input name="w"/>
    <input name="w"/>
  </interface>
  <blocks>
  </blocks>
</chart>
