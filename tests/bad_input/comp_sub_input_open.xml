<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="o" file="sub/open_input.xml"/>
  </blocks>
</chart>
