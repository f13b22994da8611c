<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1e400s"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
