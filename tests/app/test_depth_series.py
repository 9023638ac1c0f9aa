"""The depth-series generator (scripts/depth_series.py): at constant G_IIC the process zone R0 that `fracas --check`
prints for each generated scene falls with depth as docs/physics.md says (1194 m at 2 km to 48 m at
10 km, within 1 % of the notes' rounded values), and every length of a scene scales with its R0, so the
models compare non-dimensionally: the same mesh in units of R0 (element count within 1 %)."""
import os
import re
import subprocess
import tempfile
import unittest

import harness

NOTES_R0 = {2: 1194, 3: 531, 4: 298, 5: 191, 6: 133, 7: 97, 8: 75, 9: 59, 10: 48}  # m
SCRIPT = os.path.join(harness.HERE, "..", "..", "scripts", "depth_series.py")


class DepthSeries(unittest.TestCase):
    def test_process_zone_follows_the_notes_and_the_mesh_scales_with_it(self):
        with tempfile.TemporaryDirectory(prefix="fracas-depth-") as out:
            subprocess.run(["/usr/bin/python3", SCRIPT, "--out", out], check=True, capture_output=True, text=True)
            counts = {}
            for z, r0 in NOTES_R0.items():
                path = os.path.join(out, f"planar_s1.0_damage_z{z}km.xml")
                check = harness.run_fracas(["--check", path], cwd=out, check=True).stdout
                printed = float(re.search(r"^\s*R0\s+([0-9.eE+-]+) m", check, re.M).group(1))
                counts[z] = int(re.search(r"^elements\s+(\d+)", check, re.M).group(1))
                print(f"z = {z} km: R0 = {printed:.1f} m (notes {r0} m), {counts[z]} elements")
                self.assertLess(abs(printed / r0 - 1.0), 0.01, f"R0 at {z} km")
            for z, n in counts.items():
                self.assertLess(abs(n / counts[2] - 1.0), 0.01, f"the mesh at {z} km is not the 2 km mesh scaled")


if __name__ == "__main__":
    harness.main()
