<chart name="deep15" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep16.xml"/>
  </blocks>
</chart>
