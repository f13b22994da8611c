<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="g" file="sub/gain.xml"><pin name="v" value="1"/></subchart>
  </blocks>
</chart>
