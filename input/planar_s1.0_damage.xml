<!-- Planar fault at 2 km depth, sub-Rayleigh (S = 1.0), WITH off-fault damage, paper size (Okubo et al., tables 1-2):
     input/planar_s1.0.xml (25 L_c x 18.75 L_c = 77.3 km x 58 km domain with absorbing sides, ds = 79.5 m on the
     fault (R0/ds = 15), 70 km fault, the paper's abrupt nucleation patch of 3092 m) plus a damage zone: every
     element edge within 3000 m (2.5 R0) of the fault is a cohesive interface with the paper's off-fault law:
     C_I^p = 8 MPa, C_II^p from closeness to failure d_MC = 0.45 (24.51 MPa), G_IC = 700 J/m^2,
     G_IIC = 5 kJ/m^2, p^c = 1000 E, off-fault f_s = 0.6, f_d = 0.2, D_c = 1 mm (same law as
     input/planar_s1.0_damage_quick.xml).
     Oracle numbers (docs/physics.md): sigma_n = 33.32 MPa, tau0 = 13.33 MPa, sigma_xx0 = -17.93 MPa,
     sigma_1 / sigma_2 = -41.01 / -10.24 MPa, C_II^p = 24.51 MPa, D_c = 0.450 m, R0 = 1194 m, L_c = 2580 m,
     L_trans = 34600 m.  Expected (section 6): damage mostly on the extensional side, no supershear transition
     within the domain.
     Size and cost (check mode): 29358 triangles, 76469 nodes, 36225 cohesive interfaces (median h 139 m);
     stable dt 0.155 ms set by the interface penalties (the paper: 0.11 ms), time step 0.108 ms, 129047 steps to
     14 s.  Projected run time from the quick damage scene's measured rate (21626 steps x (4374 triangles +
     3256 interfaces) in 11.9 s on 1 core, 1.39e7 (triangle + interface) updates/s): 129047 x 65583 / 1.39e7
     = about 610 s (10 min) on 1 core, less on several ranks.
     The "without damage" reference (the paper's convention) is this same scene with very high cohesion, i.e.
     'Tensile strength' and 'Cohesion' set to 1e12 Pa in the Interface Law, so the model stays elastic on the
     same mesh (the stable step is somewhat larger: p^f = tau_p / (2 C_II^p) p^c becomes negligible); input/planar_s1.0.xml is the same physics with a continuous mesh. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="planar_s1.0_damage"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-38650"/>
    <Parameter name="x max" type="double" value="38650"/>
    <Parameter name="y min" type="double" value="-29000"/>
    <Parameter name="y max" type="double" value="29000"/>
    <Parameter name="Element size" type="double" value="2000"/>
    <Parameter name="Fine element size" type="double" value="79.5"/>
    <Parameter name="Growth distance" type="double" value="12000"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-35000, 0, -1546, 0, 1546, 0, 35000, 0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/>
    <Parameter name="Depth" type="double" value="2000"/>
    <Parameter name="S ratio" type="double" value="1.0"/>
  </ParameterList>
  <!-- Light Kelvin-Voigt damping, 0.2 x the elastic time step of the scene without a damage zone (kept as it is
       there, so that both have the same physics; the interface penalties make the time step here much smaller),
       against grid-scale oscillation of the split nodes (Day et al. 2005): without it the rupture time does not
       converge with the mesh (docs/accuracy.md). -->
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.00087"/>
  </ParameterList>
  <ParameterList name="Damage Zone">
    <Parameter name="Shape" type="string" value="band"/>
    <Parameter name="Half width" type="double" value="3000"/>
    <ParameterList name="Interface Law">
      <Parameter name="Tensile strength" type="double" value="8e6"/>
      <Parameter name="Closeness to failure" type="double" value="0.45"/>
      <Parameter name="Tensile fracture energy" type="double" value="700"/>
      <Parameter name="Shear fracture energy" type="double" value="5000"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="fault">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.45"/>
      <Parameter name="Output interval" type="double" value="0.01"/>
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="0"/>
        <Parameter name="Center y" type="double" value="0"/>
        <Parameter name="Length" type="double" value="3092"/>
        <Parameter name="Shape" type="string" value="abrupt"/>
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
    <Parameter name="End time" type="double" value="14.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Checkpoint">
    <Parameter name="Interval" type="double" value="5.0"/>
  </ParameterList>
</ParameterList>
