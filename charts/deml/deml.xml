<?xml version="1.0" encoding="UTF-8"?>
<!-- Dynamic emulation of mechanical loads with a PI estimator: Fig. 1 of the
     paper, deml.md equation (F), in free blocks only so it ports to DCC:

       e   = ωem − ωr
       Tl* = T̂m − Ĵm·dωem/dt − B̂m·ωem − (h + Ĵm·k)·e − k·(B̂m + h)·∫e dt

     dωem/dt is the load model's integrator input (no differentiator). The load
     is a sub-chart; loads/linear.xml and loads/pendulum.xml are interchangeable.
     Beyond (F): ∫e holds while Tl* is at its limit (anti-windup); outside the limit
     the chart is (F) exactly. -->
<chart name="deml" baseClock="125us" doc="DEML with PI estimator: the dynamometer's torque reference">
  <runtimeGroups>
    <group number="1" sampling="1ms"/>
  </runtimeGroups>
  <parameters>
    <param name="Jm_hat" value="0.0112" unit="kg·m²" doc="estimated bench inertia Ĵm"/>
    <param name="Bm_hat" value="0.01" unit="N·m·s/rad" doc="estimated bench viscous friction B̂m"/>
    <param name="k" value="50" unit="rad/s" doc="feedback gain (design rule: k = ω1)"/>
    <param name="h" value="1.3" unit="N·m·s/rad" doc="PI estimator gain (design rule: h = Jm·ω2 − B̂m)"/>
    <param name="Tl_max" value="7.3" unit="N·m" doc="limit of the dynamometer's torque reference"/>
  </parameters>
  <interface>
    <input name="omega_r" unit="rad/s" doc="measured bench speed ωr"/>
    <input name="Tm_hat" unit="N·m" doc="the DUT converter's torque estimate T̂m"/>
    <input name="Text" unit="N·m" default="0" doc="external torque on the emulated load"/>
    <output name="Tl_ref" unit="N·m" from="limit.Y" doc="dynamometer torque reference Tl*, limited"/>
    <output name="omega_em" unit="rad/s" from="load.omega_em" doc="emulated speed ωem"/>
    <output name="e" unit="rad/s" from="error.Y" doc="tracking error ωem − ωr"/>
    <output name="saturated" type="BOOL" from="sat.Q" doc="Tl* is at its limit"/>
  </interface>
  <blocks>
    <subchart name="load" file="loads/linear.xml">
      <pin name="Tm" input="Tm_hat"/>
      <pin name="Text" input="Text"/>
    </subchart>
    <block type="SUB" name="error"><pin name="X1" from="load.omega_em"/><pin name="X2" input="omega_r"/></block>
    <!-- anti-windup, beyond (F): ∫e holds while Tl* is at its limit, so the loop recovers when it leaves it -->
    <block type="NSW" name="e_int_in" comment="e, or 0 while Tl* is limited">
      <pin name="X0" from="error.Y"/><pin name="X1" value="0"/><pin name="I" from="sat.Q" feedback="true"/>
    </block>
    <block type="INT" name="int_e" comment="∫e dt"><pin name="X" from="e_int_in.Y"/><pin name="TI" value="1s"/></block>
    <!-- the two gains, from the parameters -->
    <block type="MUL" name="Jk"><pin name="X1" param="Jm_hat"/><pin name="X2" param="k"/></block>
    <block type="ADD" name="gain_p" comment="h + Ĵm·k"><pin name="X1" param="h"/><pin name="X2" from="Jk.Y"/></block>
    <block type="ADD" name="Bh"><pin name="X1" param="Bm_hat"/><pin name="X2" param="h"/></block>
    <block type="MUL" name="gain_i" comment="k·(B̂m + h)"><pin name="X1" param="k"/><pin name="X2" from="Bh.Y"/></block>
    <!-- the terms of (F) -->
    <block type="MUL" name="inertia_t" comment="Ĵm·dωem/dt"><pin name="X1" param="Jm_hat"/><pin name="X2" from="load.accel_em"/></block>
    <block type="MUL" name="friction_t" comment="B̂m·ωem"><pin name="X1" param="Bm_hat"/><pin name="X2" from="load.omega_em"/></block>
    <block type="MUL" name="p_t"><pin name="X1" from="gain_p.Y"/><pin name="X2" from="error.Y"/></block>
    <block type="MUL" name="i_t"><pin name="X1" from="gain_i.Y"/><pin name="X2" from="int_e.Y"/></block>
    <block type="ADD" name="sum"><pin name="X1" from="inertia_t.Y"/><pin name="X2" from="friction_t.Y"/><pin name="X3" from="p_t.Y"/><pin name="X4" from="i_t.Y"/></block>
    <block type="SUB" name="Tl_raw"><pin name="X1" input="Tm_hat"/><pin name="X2" from="sum.Y"/></block>
    <block type="MUL" name="neg_max"><pin name="X1" param="Tl_max"/><pin name="X2" value="-1"/></block>
    <block type="LIM" name="limit"><pin name="X" from="Tl_raw.Y"/><pin name="LU" param="Tl_max"/><pin name="LL" from="neg_max.Y"/></block>
    <block type="OR" name="sat"><pin name="I1" from="limit.QU"/><pin name="I2" from="limit.QL"/></block>
  </blocks>
</chart>
