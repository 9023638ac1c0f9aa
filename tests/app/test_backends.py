"""The backends give the same run (OpenMP build only; issue 6). The quick S = 1.0 scene with damage, run by this
build's fracas on OpenMP with 1 and with 2 threads and by a Serial build's fracas (FRACAS_SERIAL_BINARY, set by
CMake when such a build exists): the fracture traces, the fault time series and the snapshots must be bitwise the
same, since every kernel gathers per-item results in a fixed order. The energy budget sums over items with
parallel reductions, whose order depends on the thread count: it must agree to 1e-13 of each entry's scale (of
the largest entry for the quadrature residuals, differences of large sums). The same holds with multi-rate
stepping (Substeps 0)."""
import json
import os

import harness


class Backends(harness.WorkDirTest):
    def run_with(self, label, binary, *kokkos_args, substeps=None):
        directory = os.path.join(self.work, label)
        os.makedirs(directory)
        text = harness.input_scene("planar_s1.0_damage_quick")
        if substeps is not None:  # multi-rate stepping (docs/multirate.md)
            text = harness.scene_add(text, "Time", harness.param("Substeps", substeps, "int"))
        harness.write_scene(directory, "planar_s1.0_damage_quick.xml", text)
        harness.run_fracas(["--quiet", "planar_s1.0_damage_quick.xml"] + list(kokkos_args), cwd=directory,
                           check=True, timeout=900, fracas=binary)
        return os.path.join(directory, "results", "planar_s1.0_damage_quick")

    def assert_same_run(self, a, b, what):
        harness.assert_same_results(self, a, b, what, energy_tolerance=1e-13)

    def compare_backends(self, substeps=None):
        os.environ["OMP_PROC_BIND"] = "false"  # Kokkos warns without it
        one = self.run_with("openmp1", harness.options().fracas, "--kokkos-threads=1", substeps=substeps)
        two = self.run_with("openmp2", harness.options().fracas, "--kokkos-threads=2", substeps=substeps)
        for run, threads in ((one, 1), (two, 2)):
            with open(os.path.join(run, "summary.json")) as f:
                summary = json.load(f)
            self.assertEqual((summary["kokkos_backend"], summary["threads_per_rank"]), ("OpenMP", threads))
            if substeps is not None:
                self.assertGreater(summary["substeps"], 1)
        self.assert_same_run(one, two, "OpenMP 1 against 2 threads")
        serial = os.environ.get("FRACAS_SERIAL_BINARY", "")
        if not os.path.exists(serial):
            self.skipTest("no Serial build to compare with (FRACAS_SERIAL_BINARY)")
        reference = self.run_with("serial", serial, substeps=substeps)
        self.assert_same_run(reference, two, "Serial against OpenMP")

    def test_openmp_threads_and_serial_agree(self):
        self.compare_backends()

    def test_openmp_threads_and_serial_agree_with_multirate_stepping(self):
        self.compare_backends(substeps=0)


if __name__ == "__main__":
    harness.main()
