<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="Tn" value="21rpm" unit="s"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
