<chart name="gain" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="k" value="2"/></parameters>
  <interface>
    <input name="u" default="0"/>
    <output name="y" from="m.Y"/>
  </interface>
  <blocks>
    <block type="MUL" name="m"><pin name="X1" input="u"/><pin name="X2" param="k"/></block>
  </blocks>
</chart>
