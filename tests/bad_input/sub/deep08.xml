<chart name="deep08" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep09.xml"/>
  </blocks>
</chart>
