<!-- Open question 2 (docs/open-questions.md): the spread over meshes of the step-over jump with damage, at the
     widths where the jump region ends (input/studies/stepover_jump.xml, realization 0: the dilational 2400 m
     steps jump at overlaps up to 2500 m, the compressional 600 m steps only at 1250 m). The same scenes on mesh
     realizations 2 and 3 (Mesh->Realization: the nodes off the faults moved by seeded offsets). The product below
     also holds the dilational 600 m and compressional 2400 m steps, which realization 0 leaves far from the
     boundary; docs/open-questions.md ("Over meshes") ran only the boundary cells, cases 4-11 and 20-27:
       for k in 4 5 6 7 8 9 10 11 20 21 22 23 24 25 26 27; do
         /usr/bin/python3 scripts/study.py run-case input/studies/stepover_jump_realizations.xml $k; done
     and all of it runs with /usr/bin/python3 scripts/study.py run input/studies/stepover_jump_realizations.xml
     (about 1.3 min of one core per case). -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="stepover_jump_realizations"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="stepover -quick -damage"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="realization">
      <Parameter name="Path" type="string" value="Mesh->Realization"/>
      <Parameter name="Values" type="Array(int)" value="{2, 3}"/>
    </ParameterList>
    <ParameterList name="compressional">
      <Parameter name="Path" type="string" value="Generator->compressional"/>
      <Parameter name="Values" type="Array(string)" value="{false, true}"/>
    </ParameterList>
    <ParameterList name="width">
      <Parameter name="Path" type="string" value="Generator->width"/>
      <Parameter name="Values" type="Array(double)" value="{600, 2400}"/>
    </ParameterList>
    <ParameterList name="overlap">
      <Parameter name="Path" type="string" value="Generator->overlap"/>
      <Parameter name="Values" type="Array(double)" value="{0, 1250, 2500, 5000}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Set">
    <Parameter name="Output->Interval" type="double" value="10"/>
  </ParameterList>
  <Parameter name="Metrics" type="string" value="jumps step, jump delay, weakened length per km, tip damage towards step"/>
  <ParameterList name="Run">
    <Parameter name="Parallel cases" type="int" value="1"/>
    <Parameter name="Directory" type="string" value="../../studies"/>
  </ParameterList>
</ParameterList>
