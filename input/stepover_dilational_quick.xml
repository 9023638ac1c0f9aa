<!-- Dilational step-over (Okubo et al. 2019, section 'Rupture on a step-over fault system'), no off-fault
     damage, quick version. Two parallel faults of 15000 m: 'main' from (-7500, 0) to (7500, 0), nucleated in
     its middle (a tapered patch of 1440 m centred at (0, 0)), and 'step' from (5000, -600) to (20000, -600), no
     nucleation: step width 600 m (0.50 L_c), overlap 2500 m (2.09 L_c). Convention: right-lateral slip
     (sigma_xy0 > 0, the +y side moves +x), so at the +x tip of the main fault the -y side is extensional (the
     -y block pulls away from the rock ahead of the tip, unclamping it) and the +y side compressional; a second
     fault offset to -y (a right step, releasing) is the dilational step, one offset to +y (a left step,
     restraining) the compressional step. This one is offset to -y. Both faults are along x: sigma_n = 40 MPa,
     tau0 = 16 MPa, S = 1 on each. Expected (section 6, dilational): no jump to the second fault without damage;
     with damage, fractures from the +x tip of the main fault reach the second fault and nucleate a secondary
     rupture on it (the paper: at T ~ 6.8 s). Kink-table values (docs/physics.md, third row), on a fault
     along x: depth 2400.96 m, sigma_n = 40.00 MPa, tau0 = 16.00 MPa, sigma_xx0 = -21.52 MPa, sigma_1 / sigma_2
     = -49.24 / -12.29 MPa, C_II^p = 29.42 MPa, S = 1, f_s = 0.6, f_d = 0.2, D_c = 0.25 m, R0 = 552 m, L_c =
     1194 m, L_trans = 16015 m. Mesh (quick): ds = 105 m on the faults (R0/ds = 5.3), coarse 1000 m, Growth
     distance 5000 m, absorbing sides; stiffness damping 0.00116 s = 0.2 x the time step fracas picks for this
     scene without damage and without damping (5.78 ms, measured in check mode), as in the planar scenes (light
     Kelvin-Voigt damping against grid-scale oscillation of split nodes, docs/accuracy.md). No damage zone: a
     continuous mesh split along the faults (split nodes). End time 10 s. fracas in check mode on
     input/stepover_dilational_quick.xml: 8862 elements, 4775 nodes, stable dt 7.183 ms, time step 5.028 ms,
     1989 steps; main: sigma_n, tau0 = 40, 16 MPa (middle node), R0 = 552.2 m, L_c = 1193.7 m, R0/ds = 5.23;
     step: sigma_n, tau0 = 40, 16 MPa (middle node), R0 = 552.2 m, L_c = 1193.7 m, R0/ds = 5.23. Regenerate
     with: /usr/bin/python3 scripts/fault_geometry.py stepover -check build/app/fracas (every option also takes
     one dash). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="stepover_dilational_quick"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-12500"/>
    <Parameter name="x max" type="double" value="25000"/>
    <Parameter name="y min" type="double" value="-11500"/>
    <Parameter name="y max" type="double" value="10900"/>
    <Parameter name="Element size" type="double" value="1000"/>
    <Parameter name="Fine element size" type="double" value="105"/>
    <Parameter name="Growth distance" type="double" value="5000"/>
    <ParameterList name="Lines">
      <ParameterList name="main">
        <Parameter name="Points" type="Array(double)" value="{-7500, 0, 7500, 0}"/>
      </ParameterList>
      <ParameterList name="step">
        <Parameter name="Points" type="Array(double)" value="{5000, -600, 20000, -600}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/>
    <Parameter name="Depth" type="double" value="2400.96038415"/>
    <Parameter name="S ratio" type="double" value="1"/>
  </ParameterList>
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.00116"/>
  </ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="main">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.25"/>
      <Parameter name="Output interval" type="double" value="0.02"/>
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="0"/>
        <Parameter name="Center y" type="double" value="0"/>
        <Parameter name="Length" type="double" value="1440"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="step">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.25"/>
      <Parameter name="Output interval" type="double" value="0.02"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="bottom"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End time" type="double" value="10"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
