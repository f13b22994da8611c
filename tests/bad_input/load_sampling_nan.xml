<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="nanms"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
