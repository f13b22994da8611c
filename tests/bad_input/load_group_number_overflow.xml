<chart name="c" baseClock="125us">
  <runtimeGroups><group number="99999999999" sampling="1ms"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
