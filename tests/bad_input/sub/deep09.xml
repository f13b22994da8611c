<chart name="deep09" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep10.xml"/>
  </blocks>
</chart>
