<!-- Fault kink (Okubo et al. 2019, section 'Rupture along a kink'), alpha = 10 deg, WITH off-fault damage,
     paper version. Geometry: the main fault runs along x from (-12500, 0) to the kink at (0, 0), then the bend
     of 7500 m to (7386.1, 1302.4). Convention: right-lateral slip (sigma_xy0 > 0, the +y side moves +x); the
     rupture arrives at the kink running to +x, whose compressional side is +y; alpha > 0 rotates the bend
     counter-clockwise, towards +y (the paper: alpha > 0 bends on the compressional side, tau/sigma_n
     decreases). Here the bend is on the compressional (+y) side: on it sigma_n = 44.92 MPa, tau0 = 11.88 MPa,
     f0 = tau0/sigma_n = 0.264 (S = 5.21) against 0.400 (S = 1) on the main fault; 0.332 at the kink node
     (bisector normal). Nucleation: a tapered patch of 1440 m (1.2 x the paper's L_c of 1200 m) centred at
     (-10500, 0), 2000 m from the -x tip, so the rupture comes to the kink from one side as in the paper.
     Expected (section 6): without damage the rupture runs through the bend (alpha = +10 deg, after Templeton et
     al. 2009); with damage at +10 deg it is arrested at the kink and a secondary branch grows on the
     extensional side. Kink-table values (docs/physics.md, third row), on a fault along x: depth 2400.96
     m, sigma_n = 40.00 MPa, tau0 = 16.00 MPa, sigma_xx0 = -21.52 MPa, sigma_1 / sigma_2 = -49.24 / -12.29 MPa,
     C_II^p = 29.42 MPa, S = 1, f_s = 0.6, f_d = 0.2, D_c = 0.25 m, R0 = 552 m, L_c = 1194 m, L_trans = 16015 m.
     Mesh (paper): ds = 55 m on the faults (R0/ds = 10.0), coarse 2000 m, Growth distance 12000 m, absorbing
     sides; stiffness damping 0.000599 s = 0.2 x the time step fracas picks for this scene without damage and
     without damping (2.996 ms, measured in check mode), as in the planar scenes (light Kelvin-Voigt damping
     against grid-scale oscillation of split nodes, docs/accuracy.md). Damage zone: a band of 1400 m (2.54 R0)
     around all the fault lines with the kink table's off-fault law: C_I^p = 8 MPa, C_II^p from d_MC = 0.45,
     G_IC = 8 kJ/m^2, G_IIC = 90 kJ/m^2, off-fault f_s = 0.6, f_d = 0.2, D_c = 12.5 mm, p^c = 1000 E. Without
     damage in the paper's sense is the same zone with Tensile strength and Cohesion at 1e12 Pa. End time 8 s.
     fracas in check mode on input/kink_p10_damage.xml: 12351 elements, 30321 nodes, 14151 cohesive interfaces,
     stable dt 0.1127 ms, time step 0.07891 ms, 101381 steps; fault: sigma_n, tau0 = 40, 16 MPa (middle node),
     R0 = 552.2 m, L_c = 1193.7 m, R0/ds = 10.02. Regenerate with: /usr/bin/python3 scripts/fault_geometry.py
     kink -alpha 10 -paper -damage -check build/app/fracas (every option also takes one dash). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="kink_p10_damage"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-17500"/>
    <Parameter name="x max" type="double" value="12400"/>
    <Parameter name="y min" type="double" value="-10600"/>
    <Parameter name="y max" type="double" value="11900"/>
    <Parameter name="Element size" type="double" value="2000"/>
    <Parameter name="Fine element size" type="double" value="55"/>
    <Parameter name="Growth distance" type="double" value="12000"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-12500, 0, 0, 0, 7386.058, 1302.361}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/>
    <Parameter name="Depth" type="double" value="2400.96038415"/>
    <Parameter name="S ratio" type="double" value="1"/>
  </ParameterList>
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.000599"/>
  </ParameterList>
  <ParameterList name="Damage Zone">
    <Parameter name="Shape" type="string" value="band"/>
    <Parameter name="Lines" type="string" value=""/>
    <Parameter name="Half width" type="double" value="1400"/>
    <ParameterList name="Interface Law">
      <Parameter name="Tensile strength" type="double" value="8000000"/>
      <Parameter name="Closeness to failure" type="double" value="0.45"/>
      <Parameter name="Tensile fracture energy" type="double" value="8000"/>
      <Parameter name="Shear fracture energy" type="double" value="90000"/>
      <Parameter name="Dc" type="double" value="0.0125"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="fault">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.25"/>
      <Parameter name="Output interval" type="double" value="0.02"/>
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="-10500"/>
        <Parameter name="Center y" type="double" value="0"/>
        <Parameter name="Length" type="double" value="1440"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="bottom"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End time" type="double" value="8"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
