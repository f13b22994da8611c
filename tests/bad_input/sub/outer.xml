<chart name="outer" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="inner" file="gain.xml"/>
  </blocks>
</chart>
