<chart name="deep10" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep11.xml"/>
  </blocks>
</chart>
