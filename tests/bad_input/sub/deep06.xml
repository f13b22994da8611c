<chart name="deep06" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep07.xml"/>
  </blocks>
</chart>
