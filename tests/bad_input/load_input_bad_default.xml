<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <input name="w" unit="rad/s" default="fast"/>
  </interface>
  <blocks>
  </blocks>
</chart>
