<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="k" value="NaN"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
