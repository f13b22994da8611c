<chart name="deep17" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep18.xml"/>
  </blocks>
</chart>
