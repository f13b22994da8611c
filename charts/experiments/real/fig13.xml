<?xml version="1.0" encoding="UTF-8"?>
<!-- The twin of fig13.xml: the same DUT (S120_INDUCTION, Kp = 0.3 N·m·s/rad, Tn = 21 ms, ±8 N·m,
     the same setpoint and ramp) with the real pendulum on its shaft (LOAD_PENDULUM: mem = 1.5 kg,
     lem = 0.21 m, Rem = 0.242 m, Bem = 0.01 N·m·s/rad), no dynamometer. `fbchart twin fig13.xml`
     runs both and compares speed and DUT torque. The names n_set, n_r, T_dut match fig13's roles. -->
<chart name="fig13_real" baseClock="125us" doc="fig13's DUT on the real pendulum">
  <runtimeGroups>
    <group number="1" sampling="125us" doc="drive and mechanics"/>
  </runtimeGroups>
  <interface>
    <output name="n_set" unit="rpm" from="dut.r1150" doc="DUT speed reference after its ramp"/>
    <output name="n_r" unit="rpm" from="load.N" doc="shaft speed"/>
    <output name="T_dut" type="LREAL" unit="N·m" from="dut.M_ACT" doc="DUT torque"/>
  </interface>
  <blocks>
    <block type="PROFILE" name="n_ref" comment="setpoint 300 rpm from 1 s; ramp 3 s">
      <pin name="N" value="2"/>
      <pin name="T1" value="1s"/><pin name="Y1" value="0"/>
      <pin name="T2" value="1s"/><pin name="Y2" value="300"/>
    </block>
    <block type="S120_INDUCTION" name="dut">
      <pin name="p1070" from="n_ref.Y"/>
      <pin name="p1460" value="0.3"/>
      <pin name="p1462" value="21ms"/>
      <pin name="p1120" value="15"/>
      <pin name="p1121" value="1.25"/>
      <pin name="T_R0080" value="0"/>
      <pin name="OMEGA" from="load.OMEGA"/>
      <pin name="PHI" from="load.PHI"/>
    </block>
    <block type="LOAD_PENDULUM" name="load">
      <pin name="T_M" from="dut.M_ACT"/>
      <pin name="M" value="1.5"/>
      <pin name="L" value="0.21"/>
      <pin name="R" value="0.242"/>
      <pin name="B_EM" value="0.01"/>
    </block>
  </blocks>
  <experiment duration="6s" sample="1ms" speedRef="n_set" speedActual="n_r" torqueDut="T_dut"
              doc="fig13's DUT on the real pendulum"/>
</chart>
