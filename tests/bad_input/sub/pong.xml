<chart name="pong" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="a" file="ping.xml"/>
  </blocks>
</chart>
