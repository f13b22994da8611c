<?xml version="1.0" encoding="UTF-8"?>
<!-- The DEML loop of Fig. 1 as it runs on the bench, in free blocks only, for
     `make bench` (issue 19): the chart a drive engineer would write, timed
     against the same loop written by hand in C++ (bench/deml_loop.hpp), which a
     test holds bit-identical to this chart (tests/engine/test_deml_loop.cpp).

       25 µs  both torques through first-order lags (τ = 0.2 ms); the rigid bench
              J·dω/dt = Tm − Tl − B·ω − Tf, forward Euler, J = 0.0112 kg·m²,
              B = 0.01 N·m·s/rad, friction Tf·sign(ω) above 1e-3 rad/s and below
              it the net torque clamped to ±Tf (Tf = 1.2 N·m, stick-slip)
       250 µs the DUT's speed PI (Kp = 0.3 N·m·s/rad, Tn = 21 ms, ±8 N·m; the
              integration is undone in a cycle whose output clamps) on a
              reference ramping 0 → 300 rpm (31.4159 rad/s) from 0.1 s over 1 s
       1 ms   the DEML law, deml.md (F): k = 50 rad/s, h = 1.3 N·m·s/rad,
              Ĵm = 0.0112 kg·m², B̂m = 0.01 N·m·s/rad, Tl* within ±21 N·m; the
              emulated load a pendulum (m = 1.5 kg, l = 0.21 m, R = 0.2424 m,
              Bem = 0.01 N·m·s/rad), forward Euler

     Constants are literals, as the hand-written loop has them:
       h + Ĵm·k = 1.86, k·(B̂m + h) = 65.5, g·m·l = 3.09015 N·m,
       Jem = (2/5)·m·R² + m·l² = 0.101404656 kg·m², TA/Tn = 0.0119047619 (TA = 250 µs). -->
<chart name="deml_loop" baseClock="25us" doc="the DEML loop of Fig. 1 on the bench, three runtime groups">
  <runtimeGroups>
    <group number="1" sampling="25us" doc="torque lags and the bench mechanics"/>
    <group number="2" sampling="250us" doc="the DUT's speed controller"/>
    <group number="3" sampling="1ms" doc="the dynamometer's DEML law and its pendulum"/>
  </runtimeGroups>
  <parameters>
    <param name="w_target" value="300rpm" unit="rad/s" doc="speed the reference ramps to in 1 s"/>
  </parameters>
  <interface>
    <output name="omega_r" unit="rad/s" from="omega_r.Y" doc="bench speed ωr"/>
    <output name="omega_ref" unit="rad/s" from="ref.Y" doc="the DUT's speed reference"/>
    <output name="omega_em" unit="rad/s" from="omega_em.Y" doc="emulated load speed ωem"/>
    <output name="Tm" unit="N·m" from="Tm.Y" doc="DUT torque, after its lag"/>
    <output name="Tl" unit="N·m" from="Tl.Y" doc="dynamometer torque, after its lag"/>
  </interface>
  <blocks>
    <!-- 25 µs: the torque loops as first-order lags -->
    <block type="PT1" name="Tm" group="1"><pin name="X" from="Tm_ref.Y"/><pin name="T" value="0.2ms"/></block>
    <block type="PT1" name="Tl" group="1"><pin name="X" from="Tl_ref.Y"/><pin name="T" value="0.2ms"/></block>
    <!-- 25 µs: the bench, J·dω/dt = Tm − Tl − B·ω − friction -->
    <block type="SUB" name="drive" group="1"><pin name="X1" from="Tm.Y"/><pin name="X2" from="Tl.Y"/></block>
    <block type="MUL" name="visc" group="1"><pin name="X1" from="omega_r.Y" feedback="true"/><pin name="X2" value="0.01"/></block>
    <block type="SUB" name="net" group="1"><pin name="X1" from="drive.Y"/><pin name="X2" from="visc.Y"/></block>
    <block type="AVA" name="abs_w" group="1"><pin name="X" from="omega_r.Y" feedback="true"/></block>
    <block type="NSW" name="coulomb" group="1" comment="Tf·sign(ω)">
      <pin name="X0" value="1.2"/><pin name="X1" value="-1.2"/><pin name="I" from="abs_w.SN"/>
    </block>
    <block type="LIM" name="stick" group="1" comment="at rest: friction holds up to ±Tf">
      <pin name="X" from="net.Y"/><pin name="LU" value="1.2"/><pin name="LL" value="-1.2"/>
    </block>
    <block type="NCM" name="moving" group="1"><pin name="X1" from="abs_w.Y"/><pin name="X2" value="1e-3"/></block>
    <block type="NSW" name="friction" group="1">
      <pin name="X0" from="stick.Y"/><pin name="X1" from="coulomb.Y"/><pin name="I" from="moving.QU"/>
    </block>
    <block type="SUB" name="accel_net" group="1"><pin name="X1" from="net.Y"/><pin name="X2" from="friction.Y"/></block>
    <block type="DIV" name="accel" group="1"><pin name="X1" from="accel_net.Y"/><pin name="X2" value="0.0112"/></block>
    <block type="INT" name="omega_r" group="1"><pin name="X" from="accel.Y"/><pin name="TI" value="1s"/></block>

    <!-- 250 µs: the speed reference, 0 → w_target from 0.1 s over 1 s -->
    <block type="INT" name="time" group="2"><pin name="X" value="1"/><pin name="TI" value="1s"/></block>
    <block type="SUB" name="since" group="2"><pin name="X1" from="time.Y"/><pin name="X2" value="0.1"/></block>
    <block type="MUL" name="ramp" group="2"><pin name="X1" from="since.Y"/><pin name="X2" param="w_target"/></block>
    <block type="LIM" name="ref" group="2"><pin name="X" from="ramp.Y"/><pin name="LU" param="w_target"/><pin name="LL" value="0"/></block>
    <!-- 250 µs: the DUT's speed PI; a cycle whose output clamps leaves the integrator as it was -->
    <block type="SUB" name="w_err" group="2"><pin name="X1" from="ref.Y"/><pin name="X2" from="omega_r.Y"/></block>
    <block type="MUL" name="p_part" group="2"><pin name="X1" from="w_err.Y"/><pin name="X2" value="0.3"/></block>
    <block type="MUL" name="i_step" group="2"><pin name="X1" from="p_part.Y"/><pin name="X2" value="0.0119047619"/></block>
    <block type="ADD" name="i_new" group="2"><pin name="X1" from="i_part.Y" feedback="true"/><pin name="X2" from="i_step.Y"/></block>
    <block type="ADD" name="u" group="2"><pin name="X1" from="p_part.Y"/><pin name="X2" from="i_new.Y"/></block>
    <block type="LIM" name="Tm_ref" group="2"><pin name="X" from="u.Y"/><pin name="LU" value="8"/><pin name="LL" value="-8"/></block>
    <block type="OR" name="clamped" group="2"><pin name="I1" from="Tm_ref.QU"/><pin name="I2" from="Tm_ref.QL"/></block>
    <block type="NSW" name="i_in" group="2"><pin name="X0" from="i_step.Y"/><pin name="X1" value="0"/><pin name="I" from="clamped.Q"/></block>
    <block type="INT" name="i_part" group="2" comment="an accumulator: TI = TA"><pin name="X" from="i_in.Y"/><pin name="TI" value="250us"/></block>

    <!-- 1 ms: the pendulum, driven by the DUT's torque -->
    <block type="SIN" name="sin_phi" group="3"><pin name="X" from="phi_em.Y" feedback="true"/></block>
    <block type="MUL" name="gravity" group="3"><pin name="X1" from="sin_phi.Y"/><pin name="X2" value="3.09015"/></block>
    <block type="MUL" name="em_visc" group="3"><pin name="X1" from="omega_em.Y" feedback="true"/><pin name="X2" value="0.01"/></block>
    <block type="ADD" name="em_load" group="3"><pin name="X1" from="em_visc.Y"/><pin name="X2" from="gravity.Y"/></block>
    <block type="SUB" name="em_net" group="3"><pin name="X1" from="Tm.Y"/><pin name="X2" from="em_load.Y"/></block>
    <block type="DIV" name="accel_em" group="3"><pin name="X1" from="em_net.Y"/><pin name="X2" value="0.101404656"/></block>
    <block type="INT" name="phi_em" group="3" comment="forward Euler: the speed of the cycle before">
      <pin name="X" from="omega_em.Y" feedback="true"/><pin name="TI" value="1s"/>
    </block>
    <block type="INT" name="omega_em" group="3"><pin name="X" from="accel_em.Y"/><pin name="TI" value="1s"/></block>
    <!-- 1 ms: the DEML law (F), Tl* = T̂m − Ĵm·dωem/dt − B̂m·ωem − (h + Ĵm·k)·e − k·(B̂m + h)·∫e -->
    <block type="SUB" name="e" group="3"><pin name="X1" from="omega_em.Y"/><pin name="X2" from="omega_r.Y"/></block>
    <block type="INT" name="int_e" group="3"><pin name="X" from="e.Y"/><pin name="TI" value="1s"/></block>
    <block type="MUL" name="inertia_t" group="3"><pin name="X1" from="accel_em.Y"/><pin name="X2" value="0.0112"/></block>
    <block type="MUL" name="friction_t" group="3"><pin name="X1" from="omega_em.Y"/><pin name="X2" value="0.01"/></block>
    <block type="MUL" name="p_t" group="3"><pin name="X1" from="e.Y"/><pin name="X2" value="1.86"/></block>
    <block type="MUL" name="i_t" group="3"><pin name="X1" from="int_e.Y"/><pin name="X2" value="65.5"/></block>
    <block type="ADD" name="sum" group="3">
      <pin name="X1" from="inertia_t.Y"/><pin name="X2" from="friction_t.Y"/><pin name="X3" from="p_t.Y"/><pin name="X4" from="i_t.Y"/>
    </block>
    <block type="SUB" name="Tl_raw" group="3"><pin name="X1" from="Tm.Y"/><pin name="X2" from="sum.Y"/></block>
    <block type="LIM" name="Tl_ref" group="3"><pin name="X" from="Tl_raw.Y"/><pin name="LU" value="21"/><pin name="LL" value="-21"/></block>
  </blocks>
</chart>
