<chart name="deep16" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep17.xml"/>
  </blocks>
</chart>
