<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="f" file="sub/fast.xml"/>
  </blocks>
</chart>
