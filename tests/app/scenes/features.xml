<!-- Every feature of the elastic core at once, small enough for tests: an unstructured gmsh mesh refined along
     an embedded line, an initial stress, a pulse, absorbing, fixed and traction boundaries, both dampings. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="features"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-2000"/>
    <Parameter name="x max" type="double" value="2000"/>
    <Parameter name="y min" type="double" value="-1500"/>
    <Parameter name="y max" type="double" value="1500"/>
    <Parameter name="Element size" type="double" value="150"/>
    <Parameter name="Fine element size" type="double" value="60"/>
    <Parameter name="Growth distance" type="double" value="800"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-1200, 0, 0, 100, 1200, 0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Sxx" type="double" value="-20e6"/>
    <Parameter name="Syy" type="double" value="-30e6"/>
    <Parameter name="Sxy" type="double" value="10e6"/>
  </ParameterList>
  <ParameterList name="Elasticity">
    <Parameter name="Mass damping" type="double" value="0.5"/>
    <Parameter name="Stiffness damping" type="double" value="2e-5"/>
  </ParameterList>
  <ParameterList name="Initial Pulse">
    <Parameter name="Center x" type="double" value="300"/>
    <Parameter name="Center y" type="double" value="400"/>
    <Parameter name="Width" type="double" value="250"/>
    <Parameter name="Amplitude x" type="double" value="0.01"/>
    <Parameter name="Amplitude y" type="double" value="-0.005"/>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="bottom">
      <Parameter name="Type" type="string" value="fixed"/>
      <Parameter name="Fixed components" type="string" value="xy"/>
    </ParameterList>
    <ParameterList name="top">
      <Parameter name="Type" type="string" value="traction"/>
      <Parameter name="Traction y" type="double" value="-1e6"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End time" type="double" value="0.6"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Checkpoint">
    <Parameter name="Interval" type="double" value="0.25"/>
  </ParameterList>
  <ParameterList name="Run">
    <Parameter name="Quiet" type="bool" value="true"/>
  </ParameterList>
</ParameterList>
