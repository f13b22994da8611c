<chart name="deep01" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep02.xml"/>
  </blocks>
</chart>
