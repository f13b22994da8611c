<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="Ts"/></runtimeGroups>
  <parameters>
    <param name="Ts" value="1e30" unit="s"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
