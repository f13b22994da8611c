<?xml version="1.0"?>
<!DOCTYPE chart [
  <!ENTITY secret SYSTEM "file:///etc/passwd">
]>
<chart name="c" baseClock="125us" doc="&secret;">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="ADD" name="&secret;"/>
  </blocks>
</chart>
