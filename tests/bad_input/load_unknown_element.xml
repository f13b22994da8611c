<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <blok type="ADD" name="a"/>
  </blocks>
</chart>
