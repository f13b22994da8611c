<chart name="speed" baseClock="125us" doc="a speed in rad/s from an integrator, whose Y declares no unit">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <output name="w" unit="rad/s" from="i.Y"/>
  </interface>
  <blocks>
    <block type="INT" name="i" group="1"><pin name="X" value="1"/></block>
  </blocks>
</chart>
