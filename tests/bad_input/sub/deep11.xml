<chart name="deep11" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep12.xml"/>
  </blocks>
</chart>
