<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="n" type="DINT" value="1.5"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
