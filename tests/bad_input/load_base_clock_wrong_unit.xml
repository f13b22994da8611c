<chart name="c" baseClock="125rpm">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
  </blocks>
</chart>
