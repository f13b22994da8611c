<chart name="deep13" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep14.xml"/>
  </blocks>
</chart>
