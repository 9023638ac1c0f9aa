"""The nucleation patch acts with its given centre and length on any mesh: each fault node is weakened by the share
of its tributary length inside the patch (abrupt) or by the ramp averaged over it (tapered).

On a mesh that is symmetric about the patch centre (a half turn) with no node there, the two sides rupture at the same
time (the old nearest-node centre put the patch half an element off and the sides 30 ms apart at paper size);
moving the patch by a fraction of an element on one mesh moves nothing else."""
import os

import h5py
import numpy as np

import harness

R0 = 1194.0  # m, the S = 1.0 scene at 2 km depth
QUICK, FINE = 230.0, 115.0  # m, grid spacings: R0 / h = 5.2 (the quick scenes) and 10.4


def symmetric_mesh(path, centre, h):
    """A structured gmsh 2.2 mesh that a half turn about (centre, 0) maps onto itself, as it maps the shear
    rupture's one side onto the other (a mirror would flip the sign of the shear): columns of nodes at
    centre +- (k + 1/2) h, every diagonal the same way, a row of nodes on y = 0 carrying the physical line 'fault'
    about +-15 km from the centre, and the four sides (about +-20 km and +-10 km) as physical lines."""
    half_columns, half_rows = round(20000 / h), round(10000 / h)
    xs = centre + (np.arange(-half_columns, half_columns) + 0.5) * h
    ys = np.arange(-half_rows, half_rows + 1) * h
    nx, ny = len(xs), len(ys)
    node = lambda i, j: j * nx + i
    triangles = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            a, b, c, d = node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)
            triangles += [(a, b, c), (a, c, d)]
    fault_tip = (round(15000 / h) + 0.5) * h
    lines = {"left": [(node(0, j), node(0, j + 1)) for j in range(ny - 1)],
             "right": [(node(nx - 1, j), node(nx - 1, j + 1)) for j in range(ny - 1)],
             "bottom": [(node(i, 0), node(i + 1, 0)) for i in range(nx - 1)],
             "top": [(node(i, ny - 1), node(i + 1, ny - 1)) for i in range(nx - 1)],
             "fault": [(node(i, half_rows), node(i + 1, half_rows)) for i in range(nx - 1)
                       if abs(xs[i] - centre) <= fault_tip and abs(xs[i + 1] - centre) <= fault_tip]}
    harness.write_gmsh22(path, [(x, y) for y in ys for x in xs], triangles, lines)


SCENE = """<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="patch"/>
  <ParameterList name="Mesh">
    <Parameter name="Source" type="string" value="file"/><Parameter name="File" type="string" value="grid.msh"/>
  </ParameterList>
  <ParameterList name="Initial Stress">
    <Parameter name="Type" type="string" value="depth"/><Parameter name="Depth" type="double" value="2000"/>
    <Parameter name="S ratio" type="double" value="1.0"/>
  </ParameterList>
  <ParameterList name="Elasticity"><Parameter name="Stiffness damping" type="double" value="0.00275"/></ParameterList>
  <ParameterList name="Faults">
    <ParameterList name="fault">
      <Parameter name="Static friction" type="double" value="0.6"/>
      <Parameter name="Dynamic friction" type="double" value="0.2"/>
      <Parameter name="Dc" type="double" value="0.45"/>
      <ParameterList name="Nucleation">
        <Parameter name="Center x" type="double" value="{patch}"/><Parameter name="Center y" type="double" value="0"/>
        <Parameter name="Length" type="double" value="3092"/>
        <Parameter name="Shape" type="string" value="{shape}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Boundaries">
    <ParameterList name="left"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="right"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="bottom"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
    <ParameterList name="top"><Parameter name="Type" type="string" value="absorbing"/></ParameterList>
  </ParameterList>
  <ParameterList name="Time"><Parameter name="End time" type="double" value="6.5"/></ParameterList>
  <ParameterList name="Run"><Parameter name="Quiet" type="bool" value="true"/></ParameterList>
</ParameterList>
"""


def rupture_time_at(results, x):
    with h5py.File(os.path.join(results, "faults.h5"), "r") as f:
        g = f["fault"]
        xs, t = np.array(g["nodes"][:, 0]), np.array(g["rupture_time"])
    ok = t >= 0
    order = np.argsort(xs[ok])
    return float(np.interp(x, xs[ok][order], t[ok][order]))


class NucleationPatch(harness.WorkDirTest):
    def rupture(self, name, h, patch_centre, shape):
        directory = os.path.join(self.work, name)
        os.makedirs(directory)
        symmetric_mesh(os.path.join(directory, "grid.msh"), 40.0, h)
        scene = harness.write_scene(directory, "patch.xml", SCENE.format(patch=patch_centre, shape=shape))
        harness.run_fracas([scene], cwd=directory, check=True, timeout=600)
        results = os.path.join(directory, "results", "patch")
        return [rupture_time_at(results, patch_centre + side * 10 * R0) for side in (-1, 1)]

    def test_both_sides_rupture_together_without_a_node_at_the_centre(self):
        for shape in ("abrupt", "tapered"):
            minus, plus = self.rupture(shape, QUICK, 40.0, shape)
            print(f"{shape}: t_r(-10 R0) {minus:.5f} s, t_r(+10 R0) {plus:.5f} s")
            self.assertGreater(minus, 0.0)
            self.assertLess(abs(plus - minus), 0.002, shape)

    def test_moving_the_patch_by_a_fraction_of_an_element_moves_nothing_else(self):
        # The same mesh; the patch edges fall at other places between the nodes. At R0 / h = 10.4 the rupture
        # time 10 R0 ahead of the patch moves by 2.1 ms (at the quick scenes' 5.2: 7.2 ms tapered, 7.9 abrupt;
        # with the nearest-node centre of old it moved with the patch's half-element error, about 40 ms).
        times = {}
        for offset in (0.0, FINE / 3, FINE / 2):
            times[offset] = self.rupture(f"shift{offset:.0f}", FINE, 40.0 + offset, "tapered")[1]
            print(f"patch at +{offset:.1f} m: t_r(+10 R0) {times[offset]:.5f} s")
        self.assertLess(max(times.values()) - min(times.values()), 0.005)


if __name__ == "__main__":
    harness.main()
