<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="phi" value="90" unit="°"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
