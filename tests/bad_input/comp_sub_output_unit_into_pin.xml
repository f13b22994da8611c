<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="s" file="sub/speed.xml"/>
    <block type="INT" name="i" group="1"><pin name="TI" from="s.w"/></block>
  </blocks>
</chart>
