<?xml version="1.0"?>
<blocks>
  <block type="ADD" name="a"/>
</blocks>
