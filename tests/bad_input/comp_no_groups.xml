<chart name="c" baseClock="125us">
  <blocks>
    <block type="ADD" name="a"/>
  </blocks>
</chart>
