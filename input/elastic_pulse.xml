<!-- An elastic wave pulse in the tables' rock (c_p = 5773.5 m/s, c_s = 3333.3 m/s) spreading from the centre
     of a 12 km x 8 km block with absorbing sides; a fault-like line is embedded so the mesh is refined along it.
     The main job of the README: about 35k triangles, finishes in seconds on 2 cores. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="elastic_pulse"/>
  <ParameterList name="Mesh">
    <Parameter name="Source" type="string" value="generate"/>
    <Parameter name="x min" type="double" value="-6000"/>
    <Parameter name="x max" type="double" value="6000"/>
    <Parameter name="y min" type="double" value="-4000"/>
    <Parameter name="y max" type="double" value="4000"/>
    <Parameter name="Element size" type="double" value="120"/>
    <Parameter name="Fine element size" type="double" value="40"/>
    <Parameter name="Growth distance" type="double" value="2000"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-4000, -500, 4000, -500}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="Density" type="double" value="2700"/>
    <Parameter name="Young's modulus" type="double" value="75e9"/>
    <Parameter name="Poisson's ratio" type="double" value="0.25"/>
  </ParameterList>
  <ParameterList name="Initial Pulse">
    <Parameter name="Shape" type="string" value="radial"/>
    <Parameter name="Center x" type="double" value="0"/>
    <Parameter name="Center y" type="double" value="1000"/>
    <Parameter name="Width" type="double" value="400"/>
    <Parameter name="Amplitude x" type="double" value="0.01"/>
    <Parameter name="Amplitude y" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="bottom"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End time" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.1"/>
  </ParameterList>
</ParameterList>
