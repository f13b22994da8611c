<chart name="c" baseClock="125us">
  <runtimeGroups>
    <group number="1" sampling="1ms"/>
    <group number="1" sampling="2ms"/>
  </runtimeGroups>
  <blocks>
  </blocks>
</chart>
