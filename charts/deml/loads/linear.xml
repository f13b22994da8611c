<?xml version="1.0" encoding="UTF-8"?>
<!-- Linear first-order load, deml.md (3): Jem·dωem/dt + Bem·ωem = Tm − Text.
     Interface shared with loads/pendulum.xml, so the two are interchangeable. -->
<chart name="linear_load" baseClock="125us" doc="linear load: inertia Jem with viscous friction Bem">
  <runtimeGroups>
    <group number="1" sampling="1ms"/>
  </runtimeGroups>
  <parameters>
    <param name="Jem" value="0.0112" unit="kg·m²" doc="emulated moment of inertia"/>
    <param name="Bem" value="0.01" unit="N·m·s/rad" doc="emulated viscous friction"/>
  </parameters>
  <interface>
    <input name="Tm" unit="N·m" doc="driving torque (the DUT's torque estimate)"/>
    <input name="Text" unit="N·m" default="0" doc="external torque on the load"/>
    <output name="omega_em" unit="rad/s" from="omega.Y" doc="emulated speed"/>
    <output name="accel_em" unit="rad/s²" from="accel.Y" doc="emulated acceleration, the integrator's input"/>
  </interface>
  <blocks>
    <block type="MUL" name="friction" comment="Bem·ωem of the previous cycle (explicit Euler)">
      <pin name="X1" param="Bem"/>
      <pin name="X2" from="omega.Y" feedback="true"/>
    </block>
    <block type="SUB" name="net1"><pin name="X1" input="Tm"/><pin name="X2" from="friction.Y"/></block>
    <block type="SUB" name="net"><pin name="X1" from="net1.Y"/><pin name="X2" input="Text"/></block>
    <block type="DIV" name="accel"><pin name="X1" from="net.Y"/><pin name="X2" param="Jem"/></block>
    <block type="INT" name="omega" comment="ωem = ∫ accel dt (TI = 1 s)">
      <pin name="X" from="accel.Y"/>
      <pin name="TI" value="1s"/>
    </block>
  </blocks>
</chart>
