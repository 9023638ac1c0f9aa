<!-- Depth series (Okubo et al., docs/physics.md), z = 10 km: the quick planar S = 1.0 scene with
     off-fault damage (input/planar_s1.0_damage_quick.xml, at 2 km) moved to 10 km depth with a constant
     fault fracture energy G_IIC = 3 MJ/m^2, written by scripts/depth_series.py.
     Initial stress (fracas stressFromDepth): sigma_yy0 = -166.6 MPa, sigma_xy0 = 66.64 MPa,
     sigma_xx0 = -89.65 MPa; sigma_n = 166.6 MPa, tau0 = 66.64 MPa.
     Fault: D_c = 2 G / ((f_s - f_d) sigma_n) = 0.090036 m, R0 = 47.751 m, L_c = 103.21 m, R0 / c_s = 14.33 ms.
     Every length (domain, fault, nucleation patch, element sizes, Growth distance, damage-zone Half width)
     and every time (End time, Output interval, fault Output interval, Stiffness damping) is the base scene's
     times k = R0(z) / R0(2 km) = 0.04, so the model is the same in units of R0 and R0 / c_s
     (same mesh up to scale: about 4374 triangles, 3256 interfaces, 21626 steps).
     The off-fault Interface Law is kept as in the base scene (Closeness to failure 0.45, so C_II^p follows
     the stress at this depth automatically; C_I^p, G_IC, G_IIC and the off-fault D_c are not scaled).
     Without damage (the paper's convention): the same scene with 'Tensile strength' and 'Cohesion' set to
     1e12 Pa in the Interface Law. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="planar_s1.0_damage_z10km" />
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-800" />
    <Parameter name="x max" type="double" value="800" />
    <Parameter name="y min" type="double" value="-400" />
    <Parameter name="y max" type="double" value="400" />
    <Parameter name="Element size" type="double" value="48" />
    <Parameter name="Fine element size" type="double" value="9.2" />
    <Parameter name="Growth distance" type="double" value="240" />
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-600, 0, -61.84, 0, 61.84, 0, 600, 0}" />
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth" />
    <Parameter name="Depth" type="double" value="10000" />
    <Parameter name="S ratio" type="double" value="1.0" />
  </ParameterList>
  <!-- Light Kelvin-Voigt damping, 0.2 x the elastic time step of the scene without a damage zone (kept as it is
       there, so that both have the same physics; the interface penalties make the time step here much smaller),
       against grid-scale oscillation of the split nodes (Day et al. 2005): without it the rupture time does not
       converge with the mesh (docs/accuracy.md). -->
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.00011" />
  </ParameterList>
  <ParameterList name="Damage Zone">
    <Parameter name="Shape" type="string" value="band" />
    <Parameter name="Half width" type="double" value="60" />
    <ParameterList name="Interface Law">
      <!-- The off-fault Interface Law is that of the base scene, not scaled with depth: C_I^p, G_IC, G_IIC and the off-fault D_c are the same at every depth; with Closeness to failure 0.45, C_II^p follows the stress at this depth automatically. -->
      <Parameter name="Tensile strength" type="double" value="8e6" />
      <Parameter name="Closeness to failure" type="double" value="0.45" />
      <Parameter name="Tensile fracture energy" type="double" value="700" />
      <Parameter name="Shear fracture energy" type="double" value="5000" />
    </ParameterList>
  </ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="fault">
      <Parameter name="Static friction" type="double" value="0.6" />
      <Parameter name="Dynamic friction" type="double" value="0.2" />
      <Parameter name="Dc" type="double" value="0.0900360144" />
      <Parameter name="Output interval" type="double" value="0.0008" />
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="0" />
        <Parameter name="Center y" type="double" value="0" />
        <Parameter name="Length" type="double" value="123.68" />
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing" /></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing" /></ParameterList>
    <ParameterList name="bottom"><Parameter name="Type" type="string" value="absorbing" /></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="absorbing" /></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End time" type="double" value="0.28" />
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.02" />
  </ParameterList>
</ParameterList>
