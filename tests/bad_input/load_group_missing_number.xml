<chart name="c" baseClock="125us">
  <runtimeGroups><group sampling="1ms"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
