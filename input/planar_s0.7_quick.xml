<!-- Planar fault at 2 km depth, supershear (S = 0.7), no off-fault damage, quick version: R0/ds = 5.2
     (ds = 230 m on the fault), a 64 km x 28 km domain with absorbing sides and a 54 km fault, long enough for the
     transition (L_trans = 9320 m = 7.8 R0, docs/physics.md), a tapered nucleation patch of 2234 m (the
     paper's) in the middle. sigma_n = 33.32 MPa, tau0 = 14.50 MPa, L_c = 1864 m. Traction at split nodes. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="planar_s0.7_quick"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-32000"/>
    <Parameter name="x max" type="double" value="32000"/>
    <Parameter name="y min" type="double" value="-14000"/>
    <Parameter name="y max" type="double" value="14000"/>
    <Parameter name="Element size" type="double" value="1200"/>
    <Parameter name="Fine element size" type="double" value="230"/>
    <Parameter name="Growth distance" type="double" value="6000"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-27000, 0, -1117, 0, 1117, 0, 27000, 0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/>
    <Parameter name="Depth" type="double" value="2000"/>
    <Parameter name="S ratio" type="double" value="0.7"/>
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
        <Parameter name="Length" type="double" value="2234"/>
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
    <Parameter name="End time" type="double" value="8.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
