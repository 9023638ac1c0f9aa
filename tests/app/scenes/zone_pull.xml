<!-- A block pulled apart across a damage zone: the top traction ramps up, so that interfaces reach their strength
     one after another and the trace set grows from empty over the run (the traces time series test). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="zone_pull"/>
  <ParameterList name="Mesh">
    <Parameter name="Source" type="string" value="generate"/>
    <Parameter name="x min" type="double" value="0"/><Parameter name="x max" type="double" value="100"/>
    <Parameter name="y min" type="double" value="-50"/><Parameter name="y max" type="double" value="50"/>
    <Parameter name="Element size" type="double" value="10"/><Parameter name="Fine element size" type="double" value="10"/>
    <Parameter name="Growth distance" type="double" value="30"/>
    <ParameterList name="Lines"><ParameterList name="middle"><Parameter name="Points" type="Array(double)" value="{0, 0, 100, 0}"/></ParameterList></ParameterList>
  </ParameterList>
  <ParameterList name="Damage Zone"><Parameter name="Shape" type="string" value="band"/><Parameter name="Half width" type="double" value="15"/>
    <Parameter name="Trace interval" type="double" value="0.004"/>
    <ParameterList name="Interface Law"><Parameter name="Tensile strength" type="double" value="2e6"/><Parameter name="Cohesion" type="double" value="4e6"/>
      <Parameter name="Tensile fracture energy" type="double" value="20"/><Parameter name="Shear fracture energy" type="double" value="40"/></ParameterList></ParameterList>
  <ParameterList name="Boundaries"><ParameterList name="bottom"><Parameter name="Type" type="string" value="fixed"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="traction"/><Parameter name="Traction y" type="double" value="6e6"/>
      <Parameter name="Ramp time" type="double" value="0.02"/></ParameterList></ParameterList>
  <ParameterList name="Time"><Parameter name="End time" type="double" value="0.03"/></ParameterList>
  <ParameterList name="Output"><Parameter name="Interval" type="double" value="0.01"/></ParameterList>
</ParameterList>
