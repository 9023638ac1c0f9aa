<!-- Open question 1 (docs/open-questions.md): the critical kink angle at the second depth, with the geometry
     scaled by R0 (input/studies/kink_angle_depth_scaled.xml: 1200.48 m, the main fault 25 km, the bend 15 km),
     1 degree apart between the 10 degrees that pass and the 15 that stop in that sweep, with damage and without.
     Rerun (a damage case takes about 4 min of one core):
       /usr/bin/python3 scripts/study.py run input/studies/kink_angle_depth_scaled_fine.xml -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="kink_angle_depth_scaled_fine"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="kink -quick -depth 1200.48 -ds 110.4 -half-width 2800 -main 25000 -bend 15000 -nucleation-from-tip 4000 -end-time 16"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="alpha">
      <Parameter name="Path" type="string" value="Generator->alpha"/>
      <Parameter name="Values" type="Array(double)" value="{11, 12, 13, 14}"/>
    </ParameterList>
    <ParameterList name="damage">
      <Parameter name="Path" type="string" value="Generator->damage"/>
      <Parameter name="Values" type="Array(string)" value="{true, false}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Set">
    <Parameter name="Mesh->Realization" type="int" value="1"/>
    <Parameter name="Output->Interval" type="double" value="16"/>
  </ParameterList>
  <Parameter name="Metrics" type="string" value="passes bend, arrest along bend in R0, rupture time at 5 R0, branch length in R0, branch angle, branch angle to conjugate planes, weakened length per km, broken length per km, zone width"/>
  <ParameterList name="Run">
    <Parameter name="Parallel cases" type="int" value="1"/>
    <Parameter name="Directory" type="string" value="../../studies"/>
  </ParameterList>
</ParameterList>
