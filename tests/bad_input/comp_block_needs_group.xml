<chart name="c" baseClock="125us">
  <runtimeGroups>
    <group number="1" sampling="1ms"/>
    <group number="2" sampling="4ms"/>
  </runtimeGroups>
  <blocks>
    <block type="ADD" name="a"/>
  </blocks>
</chart>
