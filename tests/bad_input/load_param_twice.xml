<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="k" value="1"/>
    <param name="k" value="2"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
