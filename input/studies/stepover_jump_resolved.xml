<!-- Open question 2 (docs/open-questions.md): the step-over jump at the resolution the kink map trusts (R0/ds =
     10, ds = 55 m; input/studies/stepover_jump.xml ran the whole map at the quick R0/ds = 5.3). Only the cells
     at the edges of the quick map's jump regions, as a zipped group (compressional, width, overlap change
     together): the dilational 1200 m step without overlap and the 2400 m steps (with damage the quick map jumps
     2400 m up to 2500 m of overlap, not at 5000 m), the dilational 600 m steps without and with 1250 m of
     overlap (the no-damage boundary), and the compressional 300 m and 600 m steps (with damage 300 m jumps except
     at 5000 m of overlap, 600 m only at 1250 m); each with damage and without. The same domain as the quick map
     (-quick), so only the element size changes. About 8 min of one core per case with damage, 1 min without.
     Rerun:
       /usr/bin/python3 scripts/study.py run input/studies/stepover_jump_resolved.xml
     or as a job array: scripts/study.py slurm input/studies/stepover_jump_resolved.xml, then sbatch. -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="stepover_jump_resolved"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="stepover -quick -ds 55"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="cell">
      <ParameterList name="compressional">
        <Parameter name="Path" type="string" value="Generator->compressional"/>
        <Parameter name="Values" type="Array(string)" value="{false, false, false, false, false, false, true, true, true, true}"/>
      </ParameterList>
      <ParameterList name="width">
        <Parameter name="Path" type="string" value="Generator->width"/>
        <Parameter name="Values" type="Array(double)" value="{600, 600, 1200, 2400, 2400, 2400, 300, 300, 600, 600}"/>
      </ParameterList>
      <ParameterList name="overlap">
        <Parameter name="Path" type="string" value="Generator->overlap"/>
        <Parameter name="Values" type="Array(double)" value="{0, 1250, 0, 0, 2500, 5000, 0, 5000, 0, 1250}"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="damage">
      <Parameter name="Path" type="string" value="Generator->damage"/>
      <Parameter name="Values" type="Array(string)" value="{true, false}"/>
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
