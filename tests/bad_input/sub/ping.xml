<chart name="ping" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="b" file="pong.xml"/>
  </blocks>
</chart>
