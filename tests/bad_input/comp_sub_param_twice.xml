<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="g" file="sub/gain.xml">
      <param name="k" value="2"/>
      <param name="k" value="3"/>
    </subchart>
  </blocks>
</chart>
