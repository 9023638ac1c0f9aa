<!-- Self-similar rough fault (Okubo et al. 2019, section 'Rupture along a rough fault'; Dunham et al. 2011),
     WITH off-fault damage, quick version. Profile y(x), x = -12500 .. 12500 m, 239 points every 105 m (the fine
     element size), beta = 0.0032, seed 1 (np.random.default_rng), band lambda = 525 .. 2.5e+04 m (modes n = 1
     .. 47 of k_n = 2 pi n / 25000 m); also in rough_damage_quick.csv (x, y). Spectral convention: Y(k) =
     integral of y exp(-i k x) dx over the fault, P_h(k) = E|Y|^2 / L = (2 pi)^3 beta^2 |k|^-3 for the height
     (self-similar), so the slope dy/dx has (2 pi)^3 beta^2 |k|^-1, the paper's 'P_m(k)' (as a height spectrum
     the paper's |k|^-1 would be a typo for |k|^-3); rms over wavelengths up to lambda ~ beta lambda. This
     profile: rms height 83.3 m (expected 124.0 m over the band, a chi-square draw dominated by the longest
     wavelengths), max |y| 211.9 m, segment angles -8.59 .. 5.81 deg (rms slope 0.0462), f0 = tau0/sigma_n 0.321
     .. 0.517 on the segments (f_s = 0.6 is reached at -15.0 deg), 0 segment(s) below f_d. Nucleation: a tapered
     patch of 3000 m (2.5 L_c, 'much larger than L_c' as in the paper) centred at (0, -101.0) on the profile,
     peak friction f_d + 0.9 (f0 - f_d) at each node (fracas' default). The whole fault lies inside the
     low-cohesion band, as in the paper. Expected (section 6): without damage the rupture runs bilaterally; with
     damage the paper's abrupt patch failed to nucleate to one side and roughness-induced cracks arrested the
     other. Kink-table values (docs/physics.md, third row), on a fault along x: depth 2400.96 m, sigma_n
     = 40.00 MPa, tau0 = 16.00 MPa, sigma_xx0 = -21.52 MPa, sigma_1 / sigma_2 = -49.24 / -12.29 MPa, C_II^p =
     29.42 MPa, S = 1, f_s = 0.6, f_d = 0.2, D_c = 0.25 m, R0 = 552 m, L_c = 1194 m, L_trans = 16015 m. Mesh
     (quick): ds = 105 m on the faults (R0/ds = 5.3), coarse 1000 m, Growth distance 5000 m, absorbing sides;
     stiffness damping 0.00125 s = 0.2 x the time step fracas picks for this scene without damage and without
     damping (6.256 ms, measured in check mode), as in the planar scenes (light Kelvin-Voigt damping against
     grid-scale oscillation of split nodes, docs/accuracy.md). Damage zone: a band of 1400 m (2.54 R0) around
     all the fault lines with the kink table's off-fault law: C_I^p = 8 MPa, C_II^p from d_MC = 0.45, G_IC = 8
     kJ/m^2, G_IIC = 90 kJ/m^2, off-fault f_s = 0.6, f_d = 0.2, D_c = 12.5 mm, p^c = 1000 E. Without damage in
     the paper's sense is the same zone with Tensile strength and Cohesion at 1e12 Pa. End time 7 s. fracas in
     check mode on input/rough_damage_quick.xml: 7878 elements, 16632 nodes, 7389 cohesive interfaces, stable dt
     0.2286 ms, time step 0.16 ms, 43754 steps; fault: sigma_n, tau0 = 38.45, 16.8 MPa (middle node), R0 = 574.4
     m, L_c = 885.5 m, R0/ds = 5.49. Regenerate with: /usr/bin/python3 scripts/fault_geometry.py rough -beta
     3.2e-3 -seed 1 -damage -check build/app/fracas (every option also takes one dash). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="rough_damage_quick"/>
  <ParameterList name="Mesh">
    <Parameter name="x min" type="double" value="-17500"/>
    <Parameter name="x max" type="double" value="17500"/>
    <Parameter name="y min" type="double" value="-11300"/>
    <Parameter name="y max" type="double" value="11200"/>
    <Parameter name="Element size" type="double" value="1000"/>
    <Parameter name="Fine element size" type="double" value="105"/>
    <Parameter name="Growth distance" type="double" value="5000"/>
    <ParameterList name="Lines">
      <ParameterList name="fault">
        <Parameter name="Points" type="Array(double)" value="{-12500, 0, -12394.958, -1.089, -12289.916, -0.687, -12184.874, 1.806, -12079.832, 5.994, -11974.79, 10.877, -11869.748, 15.644, -11764.706, 20.044, -11659.664, 24.003, -11554.622, 27.05, -11449.58, 28.455, -11344.538, 28.052, -11239.496, 26.788, -11134.454, 26.098, -11029.412, 26.527, -10924.37, 27.006, -10819.328, 25.641, -10714.286, 21.324, -10609.244, 14.583, -10504.202, 6.921, -10399.16, -0.501, -10294.118, -7.398, -10189.076, -13.716, -10084.034, -18.801, -9978.992, -21.551, -9873.95, -21.492, -9768.908, -19.587, -9663.866, -17.802, -9558.824, -17.771, -9453.782, -19.797, -9348.739, -23.042, -9243.697, -26.539, -9138.655, -30.014, -9033.613, -33.844, -8928.571, -38.387, -8823.529, -43.348, -8718.487, -47.639, -8613.445, -49.75, -8508.403, -48.434, -8403.361, -43.408, -8298.319, -35.705, -8193.277, -27.355, -8088.235, -20.43, -7983.193, -16.046, -7878.151, -14.049, -7773.109, -13.555, -7668.067, -13.791, -7563.025, -14.481, -7457.983, -15.631, -7352.941, -17.196, -7247.899, -19.072, -7142.857, -21.259, -7037.815, -23.693, -6932.773, -25.699, -6827.731, -25.731, -6722.689, -22.055, -6617.647, -14.118, -6512.605, -3.429, -6407.563, 7.012, -6302.521, 14.513, -6197.479, 18.333, -6092.437, 19.875, -5987.395, 21.334, -5882.353, 23.912, -5777.311, 27.024, -5672.269, 29.038, -5567.227, 28.935, -5462.185, 27.512, -5357.143, 27.067, -5252.101, 29.642, -5147.059, 35.197, -5042.017, 41.368, -4936.975, 45.313, -4831.933, 46.168, -4726.891, 45.867, -4621.849, 47.364, -4516.807, 51.832, -4411.765, 57.588, -4306.723, 61.914, -4201.681, 63.961, -4096.639, 65.736, -3991.597, 70.045, -3886.555, 77.489, -3781.513, 85.564, -3676.471, 90.683, -3571.429, 90.944, -3466.387, 86.936, -3361.345, 80.285, -3256.303, 72.029, -3151.261, 62.627, -3046.218, 53.037, -2941.176, 44.933, -2836.134, 39.437, -2731.092, 35.934, -2626.05, 32.761, -2521.008, 29.249, -2415.966, 26.698, -2310.924, 26.779, -2205.882, 28.93, -2100.84, 29.825, -1995.798, 25.947, -1890.756, 16.895, -1785.714, 5.91, -1680.672, -3.081, -1575.63, -9.071, -1470.588, -14.694, -1365.546, -23.545, -1260.504, -36.869, -1155.462, -52.728, -1050.42, -67.964, -945.378, -80.591, -840.336, -90.337, -735.294, -97.43, -630.252, -101.514, -525.21, -102.054, -420.168, -99.63, -315.126, -96.392, -210.084, -94.946, -105.042, -96.658, 0, -101.015, 105.042, -106.559, 210.084, -112.302, 315.126, -118.244, 420.168, -124.706, 525.21, -131.513, 630.252, -138.036, 735.294, -143.906, 840.336, -149.306, 945.378, -154.289, 1050.42, -157.981, 1155.462, -159.027, 1260.504, -157.29, 1365.546, -155.024, 1470.588, -155.702, 1575.63, -161.03, 1680.672, -169.001, 1785.714, -175.36, 1890.756, -177.485, 1995.798, -176.886, 2100.84, -177.573, 2205.882, -181.744, 2310.924, -187.264, 2415.966, -189.737, 2521.008, -187.149, 2626.05, -182.262, 2731.092, -180.183, 2836.134, -183.625, 2941.176, -190.645, 3046.218, -196.902, 3151.261, -199.722, 3256.303, -199.748, 3361.345, -199.003, 3466.387, -198.073, 3571.429, -195.643, 3676.471, -190.519, 3781.513, -183.495, 3886.555, -176.931, 3991.597, -172.726, 4096.639, -171.028, 4201.681, -170.892, 4306.723, -171.775, 4411.765, -174.142, 4516.807, -178.756, 4621.849, -185.684, 4726.891, -194.014, 4831.933, -202.222, 4936.975, -208.65, 5042.017, -211.899, 5147.059, -211.327, 5252.101, -207.473, 5357.143, -201.823, 5462.185, -195.821, 5567.227, -189.949, 5672.269, -183.835, 5777.311, -177.27, 5882.353, -170.93, 5987.395, -165.918, 6092.437, -162.676, 6197.479, -160.586, 6302.521, -158.685, 6407.563, -156.574, 6512.605, -154.422, 6617.647, -152.25, 6722.689, -149.578, 6827.731, -145.991, 6932.773, -141.806, 7037.815, -137.826, 7142.857, -134.36, 7247.899, -130.744, 7352.941, -126.067, 7457.983, -120.232, 7563.025, -114.065, 7668.067, -108.342, 7773.109, -103.051, 7878.151, -97.819, 7983.193, -92.86, 8088.235, -89.009, 8193.277, -86.655, 8298.319, -84.974, 8403.361, -82.709, 8508.403, -79.756, 8613.445, -77.561, 8718.487, -77.538, 8823.529, -79.173, 8928.571, -80.07, 9033.613, -78.087, 9138.655, -73.236, 9243.697, -67.268, 9348.739, -61.535, 9453.782, -55.747, 9558.824, -49.085, 9663.866, -42.217, 9768.908, -37.572, 9873.95, -37.22, 9978.992, -40.55, 10084.034, -44.321, 10189.076, -45.183, 10294.118, -42.177, 10399.16, -36.98, 10504.202, -32.046, 10609.244, -28.718, 10714.286, -26.855, 10819.328, -25.656, 10924.37, -24.402, 11029.412, -22.58, 11134.454, -19.865, 11239.496, -16.418, 11344.538, -13.13, 11449.58, -11.178, 11554.622, -11.033, 11659.664, -11.876, 11764.706, -12.1, 11869.748, -10.513, 11974.79, -7.166, 12079.832, -3.192, 12184.874, 0.015, 12289.916, 1.544, 12394.958, 1.301, 12500, 0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/>
    <Parameter name="Depth" type="double" value="2400.96038415"/>
    <Parameter name="S ratio" type="double" value="1"/>
  </ParameterList>
  <ParameterList name="Elasticity">
    <Parameter name="Stiffness damping" type="double" value="0.00125"/>
  </ParameterList>
  <ParameterList name="Damage Zone">
    <Parameter name="Shape" type="string" value="band"/>
    <Parameter name="Lines" type="string" value=""/>
    <Parameter name="Half width" type="double" value="1400"/>
    <ParameterList name="Interface Law">
      <Parameter name="Tensile strength" type="double" value="8000000"/>
      <Parameter name="Closeness to failure" type="double" value="0.45"/>
      <Parameter name="Tensile fracture energy" type="double" value="8000"/>
      <Parameter name="Shear fracture energy" type="double" value="90000"/>
      <Parameter name="Dc" type="double" value="0.0125"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="fault">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.25"/>
      <Parameter name="Output interval" type="double" value="0.02"/>
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="0"/>
        <Parameter name="Center y" type="double" value="-101.015"/>
        <Parameter name="Length" type="double" value="3000"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="bottom"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time">
    <Parameter name="End time" type="double" value="7"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>
