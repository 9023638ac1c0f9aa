<!-- Open question 1 (docs/open-questions.md): the resolution's part of the critical angles' error bars. The kink
     of input/studies/kink_angle_fine_elastic.xml and kink_angle_fine_damage.xml (-paper, R0/ds = 10, realization
     1) at R0/ds = 15 (ds = 36.8 m), only at the angles around each critical one, as a zipped group: with damage
     8, 9 and 10 degrees (at R0/ds = 10 every mesh passes 8 and stops at 10; 9 splits 2:1), without damage 15 and 16
     (every mesh passes 15, stops at 16). Rerun (a damage case takes about 10 min of one core, one without 10 s):
       /usr/bin/python3 scripts/study.py run input/studies/kink_angle_resolution.xml -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="kink_angle_resolution"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="kink -paper -ds 36.8"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="cell">
      <ParameterList name="alpha">
        <Parameter name="Path" type="string" value="Generator->alpha"/>
        <Parameter name="Values" type="Array(double)" value="{15, 16, 8, 9, 10}"/>
      </ParameterList>
      <ParameterList name="damage">
        <Parameter name="Path" type="string" value="Generator->damage"/>
        <Parameter name="Values" type="Array(string)" value="{false, false, true, true, true}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Set">
    <Parameter name="Mesh->Realization" type="int" value="1"/>
    <Parameter name="Output->Interval" type="double" value="8"/>
  </ParameterList>
  <Parameter name="Metrics" type="string" value="passes bend, arrest along bend in R0, rupture time at 5 R0, branch length in R0, branch angle, branch angle to conjugate planes, weakened length per km, broken length per km, zone width"/>
  <ParameterList name="Run">
    <Parameter name="Parallel cases" type="int" value="1"/>
    <Parameter name="Directory" type="string" value="../../studies"/>
  </ParameterList>
</ParameterList>
