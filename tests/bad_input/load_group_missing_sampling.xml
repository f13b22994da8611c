<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
