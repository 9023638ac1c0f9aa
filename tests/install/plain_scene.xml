<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="installed"/>
  <ParameterList name="Mesh">
    <Parameter name="Source" type="string" value="structured"/>
    <Parameter name="x max" type="double" value="1000"/>
    <Parameter name="y max" type="double" value="500"/>
    <Parameter name="Element size" type="double" value="50"/>
  </ParameterList>
  <ParameterList name="Initial Pulse">
    <Parameter name="Center x" type="double" value="500"/>
    <Parameter name="Center y" type="double" value="250"/>
    <Parameter name="Amplitude x" type="double" value="0.001"/>
  </ParameterList>
  <ParameterList name="Time"><Parameter name="End time" type="double" value="0.05"/></ParameterList>
  <ParameterList name="Run"><Parameter name="Quiet" type="bool" value="true"/></ParameterList>
</ParameterList>
