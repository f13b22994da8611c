<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="0.5ns"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
