<chart name="c" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <subchart name="me" file="load_recursion_self.xml"/>
  </blocks>
</chart>
