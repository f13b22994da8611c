<chart name="deep03" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep04.xml"/>
  </blocks>
</chart>
