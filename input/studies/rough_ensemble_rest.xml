<!-- Open question 3 (docs/open-questions.md): the rough fault's state once it has stopped sliding. The first seed
     of each amplitude of input/studies/rough_ensemble.xml run to 120 s (input/studies/rough_ensemble_long.xml
     stops at 40 s, where the median slip rate is still 0.04 m/s, falling by an e-fold every 12 s), with a record
     every 20 s, so that the residual ratio tau / -sigma_n of the stopped points and the stopped share can be read
     at rest. Rerun (about 10 min of one core per case):
       /usr/bin/python3 scripts/study.py run input/studies/rough_ensemble_rest.xml -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="rough_ensemble_rest"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="rough -damage -quick -lambda-min 525 -end-time 120"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="beta">
      <Parameter name="Path" type="string" value="Generator->beta"/>
      <Parameter name="Values" type="Array(double)" value="{0.002, 0.0032}"/>
    </ParameterList>
    <ParameterList name="seed">
      <Parameter name="Path" type="string" value="Generator->seed"/>
      <Parameter name="Values" type="Array(int)" value="{1}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Set">
    <Parameter name="Output->Interval" type="double" value="20"/>
  </ParameterList>
  <Parameter name="Metrics" type="string" value="ruptures whole fault, rupture extent in R0, median slip rate at end, stopped share, opened share, residual ratio mean, residual ratio std, residual ratio slope correlation, residual shear mean, residual shear std, residual shear slope correlation, residual normal mean, residual normal std, residual normal slope correlation, prestress shear std, prestress shear slope correlation, prestress normal std, prestress normal slope correlation, weakened per km against slope, zone width against slope, weakened per km against curvature, zone width against curvature, zone width, weakened length per km"/>
  <ParameterList name="Run">
    <Parameter name="Parallel cases" type="int" value="1"/>
    <Parameter name="Directory" type="string" value="../../studies"/>
  </ParameterList>
</ParameterList>
