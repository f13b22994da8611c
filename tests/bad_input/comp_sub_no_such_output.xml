<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="g" file="sub/gain.xml"/>
    <block type="ADD" name="a"><pin name="X1" from="g.z"/></block>
  </blocks>
</chart>
