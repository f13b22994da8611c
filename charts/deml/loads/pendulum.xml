<?xml version="1.0" encoding="UTF-8"?>
<!-- Rigid pendulum, deml.md (12)-(14):
       dωem/dt = (Tm − Bem·ωem − g·mem·lem·sin φem − Text) / Jem,  dφem/dt = ωem,
       Jem = (2/5)·mem·Rem² + mem·lem²  (ball of radius Rem on a rod of length lem).
     Same interface as loads/linear.xml. -->
<chart name="pendulum_load" baseClock="125us" doc="rigid pendulum: ball mem, radius Rem, rod lem">
  <runtimeGroups>
    <group number="1" sampling="1ms"/>
  </runtimeGroups>
  <parameters>
    <param name="mem" value="0.5" unit="kg" doc="mass of the pendulum's ball"/>
    <param name="lem" value="0.21" unit="m" doc="length of the rod (axis to ball centre)"/>
    <param name="Rem" value="0.242" unit="m" doc="radius of the ball"/>
    <param name="Bem" value="0.01" unit="N·m·s/rad" doc="emulated viscous friction"/>
    <param name="g" value="9.81" unit="m/s²" doc="gravitational acceleration"/>
    <param name="two_fifths" value="0.4" doc="the ball's own inertia factor, (2/5)·m·R²"/>
  </parameters>
  <interface>
    <input name="Tm" unit="N·m" doc="driving torque (the DUT's torque estimate)"/>
    <input name="Text" unit="N·m" default="0" doc="external torque on the load"/>
    <output name="omega_em" unit="rad/s" from="omega.Y" doc="emulated speed"/>
    <output name="accel_em" unit="rad/s²" from="accel.Y" doc="emulated acceleration, the integrator's input"/>
    <output name="phi_em" unit="rad" from="phi.Y" doc="emulated angle"/>
    <output name="Jem" unit="kg·m²" from="inertia.Y" doc="inertia by (14)"/>
  </interface>
  <blocks>
    <block type="MUL" name="ball"><pin name="X1" param="two_fifths"/><pin name="X2" param="mem"/><pin name="X3" param="Rem"/><pin name="X4" param="Rem"/></block>
    <block type="MUL" name="rod"><pin name="X1" param="mem"/><pin name="X2" param="lem"/><pin name="X3" param="lem"/></block>
    <block type="ADD" name="inertia"><pin name="X1" from="ball.Y"/><pin name="X2" from="rod.Y"/></block>
    <block type="MUL" name="friction"><pin name="X1" param="Bem"/><pin name="X2" from="omega.Y" feedback="true"/></block>
    <block type="SIN" name="sin_phi"><pin name="X" from="phi.Y" feedback="true"/></block>
    <block type="MUL" name="gravity"><pin name="X1" param="g"/><pin name="X2" param="mem"/><pin name="X3" param="lem"/><pin name="X4" from="sin_phi.Y"/></block>
    <block type="ADD" name="load"><pin name="X1" from="friction.Y"/><pin name="X2" from="gravity.Y"/><pin name="X3" input="Text"/></block>
    <block type="SUB" name="net"><pin name="X1" input="Tm"/><pin name="X2" from="load.Y"/></block>
    <block type="DIV" name="accel"><pin name="X1" from="net.Y"/><pin name="X2" from="inertia.Y"/></block>
    <block type="INT" name="omega"><pin name="X" from="accel.Y"/><pin name="TI" value="1s"/></block>
    <block type="INT" name="phi"><pin name="X" from="omega.Y"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
