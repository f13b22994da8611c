<chart name="deep04" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="d" file="deep05.xml"/>
  </blocks>
</chart>
