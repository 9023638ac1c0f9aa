<!-- Planar fault at 2 km depth, sub-Rayleigh (S = 1.0), no off-fault damage, quick version: R0/ds = 5.2
     (ds = 230 m on the fault), a 40 km x 20 km domain with absorbing sides, a 30 km fault with a tapered
     nucleation patch of 3092 m (the paper's patch, about 1.2 L_c) in the middle. Traction at split nodes.
     docs/physics.md: sigma_n = 33.32 MPa, tau0 = 13.33 MPa, R0 = 1194 m, L_c = 2580 m. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="planar_s1.0_quick"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-20000"/>
    <Parameter name="x max" type="double" value="20000"/>
    <Parameter name="y min" type="double" value="-10000"/>
    <Parameter name="y max" type="double" value="10000"/>
    <Parameter name="Element size" type="double" value="1200"/>
    <Parameter name="Fine element size" type="double" value="230"/>
    <Parameter name="Growth distance" type="double" value="6000"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-15000, 0, -1546, 0, 1546, 0, 15000, 0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/>
    <Parameter name="Depth" type="double" value="2000"/>
    <Parameter name="S ratio" type="double" value="1.0"/>
  </ParameterList>
  <!-- Light Kelvin-Voigt damping, 0.2 x the time step, against grid-scale oscillation of the split nodes
       (Day et al. 2005): without it the rupture time does not converge with the mesh (docs/accuracy.md). -->
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.00275"/>
  </ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="fault">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.45"/>
      <Parameter name="Output interval" type="double" value="0.02"/>
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="0"/>
        <Parameter name="Center y" type="double" value="0"/>
        <Parameter name="Length" type="double" value="3092"/>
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
    <Parameter name="End time" type="double" value="7.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
