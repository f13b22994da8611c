<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="s" file="sub/outer.xml">
      <use subchart="inner2" file="sub/gain.xml"/>
    </subchart>
  </blocks>
</chart>
