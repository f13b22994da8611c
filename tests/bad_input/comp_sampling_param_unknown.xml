<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="Tss"/></runtimeGroups>
  <parameters>
    <param name="Ts" value="1ms" unit="s"/>
  </parameters>
  <blocks>
  </blocks>
</chart>
