<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="n" type="INT" value="40000"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
