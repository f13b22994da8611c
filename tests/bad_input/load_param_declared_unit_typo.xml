<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="w" value="1500" unit="rmp"/>
  </parameters>
  <blocks>
    <block type="ADD" name="a" group="1"><pin name="X1" param="w"/></block>
  </blocks>
</chart>
