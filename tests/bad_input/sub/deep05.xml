<chart name="deep05" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep06.xml"/>
  </blocks>
</chart>
