<!-- Open question 3 (docs/open-questions.md): the rough-fault ensemble of input/studies/rough_ensemble.xml at the
     resolution the kink map trusts (R0/ds = 10, ds = 55 m instead of the quick 105 m), for its first 5 seeds
     at both amplitudes (beta = 2e-3 and 3.2e-3). The shortest wavelength stays at 525 m, so each draw's profile
     is the quick ensemble's (sampled every 55 m instead of 105 m) and the two ensembles differ only in the mesh:
     what changes between them is the resolution's error. The same domain, damage zone, 15 s and metrics.
     About 6 min of one core per case. Rerun:
       /usr/bin/python3 scripts/study.py run input/studies/rough_ensemble_resolved.xml
     or as a job array: scripts/study.py slurm input/studies/rough_ensemble_resolved.xml, then sbatch. -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="rough_ensemble_resolved"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="rough -damage -quick -ds 55 -lambda-min 525 -end-time 15"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="beta">
      <Parameter name="Path" type="string" value="Generator->beta"/>
      <Parameter name="Values" type="Array(double)" value="{0.002, 0.0032}"/>
    </ParameterList>
    <ParameterList name="seed">
      <Parameter name="Path" type="string" value="Generator->seed"/>
      <Parameter name="Values" type="Array(int)" value="{1, 2, 3, 4, 5}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Set">
    <Parameter name="Output->Interval" type="double" value="15"/>
  </ParameterList>
  <Parameter name="Metrics" type="string" value="ruptures whole fault, rupture extent in R0, median slip rate at end, stopped share, opened share, residual ratio mean, residual ratio std, residual ratio slope correlation, residual shear mean, residual shear std, residual shear slope correlation, residual normal mean, residual normal std, residual normal slope correlation, prestress shear std, prestress shear slope correlation, prestress normal std, prestress normal slope correlation, weakened per km against slope, zone width against slope, weakened per km against curvature, zone width against curvature, zone width, weakened length per km"/>
  <ParameterList name="Run">
    <Parameter name="Parallel cases" type="int" value="1"/>
    <Parameter name="Directory" type="string" value="../../studies"/>
  </ParameterList>
</ParameterList>
