<!-- Open question 3 (docs/open-questions.md): damage and residual stress on rough faults. The self-similar rough
     fault of scripts/fault_geometry.py (25 km, the kink table's stress, R0 = 552 m) for 10 seeds of its profile
     and 2 amplitude-to-wavelength ratios (beta = 2e-3 and 3.2e-3, the paper's), with the damage zone, the
     shortest wavelength fixed at 525 m so that the profile does not change with the mesh: whether and where the
     rupture arrests, what stresses the rupture leaves along the fault (tau / -sigma_n where it has stopped, tau
     and -sigma_n everywhere, against the prestress; mean, spread, correlation with the local slope), and the
     damage against the local slope. The quick resolution (R0/ds = 5.3), 15 s: at the generator's 7 s 97 % of
     the fault still slides (at f_d, by construction); at 15 s still 99 % (input/studies/rough_ensemble_long.xml
     runs two draws to 40 s). Rougher profiles do not fit this stress: at beta = 4e-3 2 of the 10 seeds,
     at 5e-3 3 of them, at 1e-2 all 10 have a segment steeper than -15 degrees, where tau0 / sigma_n reaches f_s
     and the fault would slip at once (the generator refuses them), so an ensemble there would keep only its
     smoother draws. Rerun:
       /usr/bin/python3 scripts/study.py run input/studies/rough_ensemble.xml
     or as a job array: scripts/study.py slurm input/studies/rough_ensemble.xml, then sbatch. -->
<ParameterList name="Study">
  <Parameter name="Name" type="string" value="rough_ensemble"/>
  <ParameterList name="Generator">
    <Parameter name="Arguments" type="string" value="rough -damage -quick -lambda-min 525 -end-time 15"/>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="beta">
      <Parameter name="Path" type="string" value="Generator->beta"/>
      <Parameter name="Values" type="Array(double)" value="{0.002, 0.0032}"/>
    </ParameterList>
    <ParameterList name="seed">
      <Parameter name="Path" type="string" value="Generator->seed"/>
      <Parameter name="Values" type="Array(int)" value="{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}"/>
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
