<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="o" file="sub/outer.xml">
      <use subchart="inner"><param name="k" value="2"/></use>
      <use subchart="inner"><param name="k" value="3"/></use>
    </subchart>
  </blocks>
</chart>
