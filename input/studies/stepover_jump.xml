<!-- Open question 2 (docs/open-questions.md): how damage changes the jump across a step-over. Two parallel
     faults of 15 km (scripts/fault_geometry.py stepover: the kink table's stress, R0 = 552 m), the second
     starting `overlap` before the first's +x tip and offset by `width`, dilational (the releasing step, to -y)
     and compressional (to +y), with the damage zone and without it: whether the rupture jumps, and how long after
     the first fault's rupture reached its tip. Widths and overlaps in R0: 0.54 to 4.3 and 0 to 9.1. The
     quick resolution (R0/ds = 5.3), one mesh realization (add a Mesh->Realization sweep for the spread); the
     dilational cases run first. Rerun:
       /usr/bin/python3 scripts/study.py run input/studies/stepover_jump.xml
     or as a job array: scripts/study.py slurm input/studies/stepover_jump.xml, then sbatch. -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="stepover_jump"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="stepover -quick"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="compressional">
      <Parameter name="Path" type="string" value="Generator->compressional"/>
      <Parameter name="Values" type="Array(string)" value="{false, true}"/>
    </ParameterList>
    <ParameterList name="width">
      <Parameter name="Path" type="string" value="Generator->width"/>
      <Parameter name="Values" type="Array(double)" value="{300, 600, 1200, 2400}"/>
    </ParameterList>
    <ParameterList name="overlap">
      <Parameter name="Path" type="string" value="Generator->overlap"/>
      <Parameter name="Values" type="Array(double)" value="{0, 1250, 2500, 5000}"/>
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
