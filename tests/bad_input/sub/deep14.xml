<chart name="deep14" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep15.xml"/>
  </blocks>
</chart>
