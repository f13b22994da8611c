<chart name="logic" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks><block type="NOT" name="n"><pin name="I" value="1"/></block></blocks>
</chart>
