<!-- A block sliding on a fault inside a damage zone far enough (about one element) for the fault's fixed pairs
     to hand over to the contact search (Scene->Contact, Broken interfaces): the restart test stops it after
     the hand-over and continues on another rank count. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="zone_slide"/>
  <ParameterList name="Mesh">
    <Parameter name="Source" type="string" value="generate"/>
    <Parameter name="x min" type="double" value="0"/><Parameter name="x max" type="double" value="200"/>
    <Parameter name="y min" type="double" value="-30"/><Parameter name="y max" type="double" value="30"/>
    <Parameter name="Element size" type="double" value="10"/><Parameter name="Fine element size" type="double" value="10"/>
    <Parameter name="Growth distance" type="double" value="30"/>
    <ParameterList name="Lines"><ParameterList name="fault"><Parameter name="Points" type="Array(double)" value="{0, 0, 200, 0}"/></ParameterList></ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress"><Parameter name="Type" type="string" value="tensor"/><Parameter name="Syy" type="double" value="-10e6"/><Parameter name="Sxy" type="double" value="2e6"/></ParameterList>
  <ParameterList name="Damage Zone"><Parameter name="Shape" type="string" value="band"/><Parameter name="Half width" type="double" value="10"/>
    <ParameterList name="Interface Law"><Parameter name="Tensile strength" type="double" value="1e9"/><Parameter name="Cohesion" type="double" value="1e9"/></ParameterList></ParameterList>
  <ParameterList name="Faults"><ParameterList name="fault"><Parameter name="Method" type="string" value="penalty"/><Parameter name="Static friction" type="double" value="0.21"/><Parameter name="Dynamic friction" type="double" value="0.2"/><Parameter name="Dc" type="double" value="0.1"/></ParameterList></ParameterList>
  <ParameterList name="Contact"><Parameter name="Broken interfaces" type="bool" value="true"/><Parameter name="Static friction" type="double" value="0.2"/><Parameter name="Dynamic friction" type="double" value="0.2"/></ParameterList>
  <ParameterList name="Boundaries"><ParameterList name="bottom"><Parameter name="Type" type="string" value="fixed"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="traction"/><Parameter name="Traction x" type="double" value="1e6"/></ParameterList></ParameterList>
  <ParameterList name="Elasticity"><Parameter name="Stiffness damping" type="double" value="6e-4"/></ParameterList>
  <ParameterList name="Time"><Parameter name="End time" type="double" value="1.1"/></ParameterList>
  <ParameterList name="Output"><Parameter name="Interval" type="double" value="0.55"/></ParameterList>
</ParameterList>
