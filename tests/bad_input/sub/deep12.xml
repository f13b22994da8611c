<chart name="deep12" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep13.xml"/>
  </blocks>
</chart>
