<chart name="deep07" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep08.xml"/>
  </blocks>
</chart>
