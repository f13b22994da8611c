<?xml version="1.0" encoding="UTF-8"?>
<!-- Fig. 15: a 10 Hz (62.8 rad/s) sinusoidal speed setpoint: up to 300 rpm by 0.7 s, then
     300 rpm ± 100 rpm from 1 s, no ramp in the DUT, on the pendulum mem = 1.5 kg. Around 300 rpm the shaft never stops, so the bench's
     Coulomb friction is a steady disturbance the PI estimator removes. ωr tracks ωem at 10 Hz;
     the run reports the amplitude ratio and phase of ωr/ωem there.
     The bench (bench.xml): S120 DUT (Kp = 0.3 N·m·s/rad, Tn = 21 ms, ±8 N·m) and S120
     dynamometer (±7.3 N·m) on one shaft (J = 0.0112 kg·m², B = 0.01 N·m·s/rad, 1.2 N·m
     friction); the DEML chart (k = 50 rad/s, h = 1.3 N·m·s/rad) at Ts = 1 ms
     (another with "set Ts=2ms" on the command line). docs/experiments.md explains the choices. -->
<chart name="fig15" baseClock="125us" doc="sinusoidal speed 300 ± 100 rpm at 10 Hz, pendulum mem = 1.5 kg">
  <runtimeGroups>
    <group number="1" sampling="125us" doc="drives, mechanics, setpoints"/>
    <group number="2" sampling="Ts" doc="the DCC chart"/>
  </runtimeGroups>
  <parameters>
    <param name="Ts" value="1ms" unit="s" doc="sampling time of the DCC chart"/>
  </parameters>
  <interface>
    <output name="n_set" unit="rpm" from="bench.n_set" doc="DUT speed reference after its ramp"/>
    <output name="n_r" unit="rpm" from="bench.n_r" doc="bench speed"/>
    <output name="n_em" unit="rpm" from="bench.n_em" doc="emulated load speed"/>
    <output name="T_dut" type="LREAL" unit="N·m" from="bench.T_dut" doc="DUT torque"/>
    <output name="T_dyno" type="LREAL" unit="N·m" from="bench.T_dyno" doc="dynamometer torque"/>
    <output name="saturated" type="BOOL" from="bench.saturated" doc="dynamometer torque reference at its limit"/>
  </interface>
  <blocks>
    <block type="PROFILE" name="base" group="1" comment="300 rpm, reached from 0.2 s to 0.7 s">
      <pin name="N" value="2"/>
      <pin name="T1" value="0.2s"/><pin name="Y1" value="0"/>
      <pin name="T2" value="0.7s"/><pin name="Y2" value="300"/>
    </block>
    <block type="SINE" name="wave" group="1" comment="± 100 rpm at 10 Hz from 1 s">
      <pin name="AMP" value="100"/><pin name="F" value="10Hz"/><pin name="T0" value="1s"/>
    </block>
    <block type="ADD" name="n_ref" group="1"><pin name="X1" from="base.Y"/><pin name="X2" from="wave.Y"/></block>
    <subchart name="bench" file="bench.xml">
      <use subchart="dyn.load" file="../deml/loads/pendulum.xml"><param name="mem" value="1.5"/></use>
      <param name="ramp" value="0"/>
      <param name="ramp_down" value="0"/>
      <pin name="n_ref" from="n_ref.Y"/>
    </subchart>
  </blocks>
  <experiment duration="4s" sample="1ms" speedRef="n_set" speedActual="n_r" speedEmulated="n_em"
              torqueDut="T_dut" torqueDyno="T_dyno" saturated="saturated"
              detailFrom="3s" detailTo="4s" frequency="10Hz" doc="sinusoidal speed 300 ± 100 rpm at 10 Hz, pendulum mem = 1.5 kg"/>
</chart>
