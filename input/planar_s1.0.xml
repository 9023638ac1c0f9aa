<!-- Planar fault at 2 km depth, S = 1.0, no off-fault damage, paper size (Okubo et al., tables 1-2): a
     25 L_c x 18.75 L_c domain (77.3 km x 58 km, L_c = 3092 m the paper's patch length for S = 1.0) with absorbing
     sides, ds = 79.5 m on the fault (R0/ds = 15), a 70 km fault with the paper's abrupt nucleation patch of
     3092 m in the middle (fault nodes sit exactly at its edges). Traction at split nodes, elastic time step. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="planar_s1.0"/>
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
  <!-- Light Kelvin-Voigt damping, 0.2 x the time step, against grid-scale oscillation of the split nodes
       (Day et al. 2005): without it the rupture time does not converge with the mesh (docs/accuracy.md). -->
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.00087"/>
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
