<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <output name="n" unit="rpm" from="s.w"/>
  </interface>
  <blocks>
    <subchart name="s" file="sub/speed.xml"/>
  </blocks>
</chart>
