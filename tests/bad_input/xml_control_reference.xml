<chart name="esc" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="INT" name="ramp" doc="a terminal escape &#x1B;[2J"><pin name="X" value="1"/></block>
  </blocks>
</chart>
