<chart name="nul" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="rate" value="2&#0;5" unit="rad/s"/></parameters>
  <blocks>
    <block type="INT" name="ramp"><pin name="X" param="rate"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
