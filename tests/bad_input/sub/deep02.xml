<chart name="deep02" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep03.xml"/>
  </blocks>
</chart>
