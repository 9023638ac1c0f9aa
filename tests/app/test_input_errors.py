"""Bad input gets a clear message naming the cause and a non-zero exit, and never touches earlier results;
a run that blows up is reported and leaves the earlier results intact as well."""
import os
import re
import tempfile
import unittest

import harness


class InputErrorCase(unittest.TestCase):
    """Runs a good scene once; every refused run must leave its results untouched."""

    @classmethod
    def setUpClass(cls):
        # A finished earlier run whose results must survive everything below.
        cls._tmp = tempfile.TemporaryDirectory(prefix="fracas-app-")
        cls.work = cls._tmp.name
        good = harness.write_scene(cls.work, "good.xml", harness.scene_text("features.xml"))
        harness.run_fracas([good], cwd=cls.work, check=True)
        cls.results = os.path.join(cls.work, "results", "features")
        cls.before = harness.tree_digest(cls.results)
        assert cls.before, "the good run wrote nothing"

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()

    def refused(self, text, *expected, code=2, extra=()):
        path = harness.write_scene(self.work, "bad.xml", text)
        result = harness.run_fracas(list(extra) + [path], cwd=self.work)
        message = result.stdout + result.stderr
        self.assertEqual(result.returncode, code, message)
        for word in expected:
            self.assertRegex(message, re.escape(word))
        self.assertEqual(harness.tree_digest(self.results), self.before, "earlier results were touched")
        return message


class BadInput(InputErrorCase):
    def test_malformed_xml(self):
        text = harness.scene_text("features.xml").replace("</ParameterList>\n</ParameterList>", "</ParameterList>")
        message = self.refused(text[: len(text) // 2], "malformed XML")
        self.assertNotRegex(message, r"\.cpp|Throw number|Throw test", "Teuchos internals in the message")

    def test_unknown_parameter_is_named_with_its_sublist_and_a_suggestion(self):
        text = harness.scene_text("features.xml").replace('name="Poisson', 'name="Poison')
        text = text.replace('"Mass damping"', '"Mass dampng"')
        self.refused(text, "unknown parameter 'Mass dampng'", "Scene->Elasticity", "did you mean 'Mass damping'")

    def test_unknown_sublist(self):
        text = harness.scene_text("features.xml").replace('name="Initial Pulse"', 'name="Initial Pulses"')
        self.refused(text, "unknown parameter 'Initial Pulses'", "in Scene")

    def test_wrong_type(self):
        text = harness.scene_text("features.xml").replace(
            '<Parameter name="End time" type="double" value="0.6"/>',
            '<Parameter name="End time" type="string" value="soon"/>')
        self.refused(text, "'End time'", "Scene->Time", "type")

    def test_out_of_range(self):
        text = harness.scene_text("features.xml").replace(
            '<Parameter name="Mass damping" type="double" value="0.5"/>',
            '<Parameter name="Mass damping" type="double" value="-1"/>')
        self.refused(text, "'Mass damping'", "Scene->Elasticity", "out of range")

    def test_missing_mesh_file(self):
        text = harness.scene_text("features.xml")
        start, end = text.index('<ParameterList name="Mesh">'), text.index("<ParameterList name=\"Initial Stress\">")
        text = text[:start] + ('<ParameterList name="Mesh"><Parameter name="Source" type="string" value="file"/>'
                               '<Parameter name="File" type="string" value="no-such-mesh.msh"/></ParameterList>\n'
                               ) + text[end:]
        self.refused(text, "no-such-mesh.msh")

    def test_broken_mesh_file(self):
        with open(os.path.join(self.work, "broken.msh"), "w") as f:
            f.write("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 garbage\n")
        text = harness.scene_text("features.xml")
        start, end = text.index('<ParameterList name="Mesh">'), text.index("<ParameterList name=\"Initial Stress\">")
        text = text[:start] + ('<ParameterList name="Mesh"><Parameter name="Source" type="string" value="file"/>'
                               '<Parameter name="File" type="string" value="broken.msh"/></ParameterList>\n'
                               ) + text[end:]
        self.refused(text, "broken.msh")

    def test_unstable_time_step_is_refused(self):
        text = harness.scene_text("features.xml").replace(
            '<Parameter name="End time" type="double" value="0.6"/>',
            '<Parameter name="End time" type="double" value="0.6"/><Parameter name="Time step" type="double" '
            'value="0.05"/>')
        self.refused(text, "'Time step'", "exceeds the stable limit", "Force time step")

    def test_unknown_boundary_and_output_field(self):
        text = harness.scene_text("features.xml").replace('name="top"', 'name="roof"')
        self.refused(text, "'roof'", "not a boundary of the mesh", "top")
        text = harness.scene_text("features.xml").replace(
            '<Parameter name="Interval" type="double" value="0.1"/>',
            '<Parameter name="Interval" type="double" value="0.1"/>'
            '<Parameter name="Fields" type="string" value="displacement, strain"/>')
        self.refused(text, "'strain'", "available")

    def test_two_ranks_report_the_error_too(self):
        text = harness.scene_text("features.xml").replace('"Mass damping"', '"Mass dampng"')
        path = harness.write_scene(self.work, "bad.xml", text)
        result = harness.run_fracas([path], ranks=2, cwd=self.work)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("Mass dampng", result.stdout + result.stderr)

    def test_forced_unstable_run_fails_and_keeps_earlier_results(self):
        text = harness.scene_text("features.xml").replace(
            '<Parameter name="End time" type="double" value="0.6"/>',
            '<Parameter name="End time" type="double" value="0.6"/><Parameter name="Time step" type="double" '
            'value="0.012"/><Parameter name="Force time step" type="bool" value="true"/>')
        self.refused(text, "non-finite", "unstable", code=3)
        self.assertTrue(os.path.isdir(self.results + ".failed"), "the failed run is not kept for inspection")


class BadFaultInput(InputErrorCase):
    """Bad friction and fault geometry, on the quick planar scene."""

    def planar(self):
        with open(os.path.join(harness.HERE, "..", "..", "input", "planar_s1.0_quick.xml")) as f:
            return f.read()

    def test_dynamic_friction_above_static(self):
        text = self.planar().replace('name="Dynamic friction" type="double" value="0.2"',
                                     'name="Dynamic friction" type="double" value="0.7"')
        self.refused(text, "'Dynamic friction'", "exceeds 'Static friction'", "Scene->Faults->fault")

    def test_non_positive_critical_slip(self):
        text = self.planar().replace('name="Dc" type="double" value="0.45"', 'name="Dc" type="double" value="0"')
        self.refused(text, "'Dc'", "must be positive")

    def test_nucleation_patch_outside_the_fault(self):
        text = self.planar().replace('<Parameter name="Center x" type="double" value="0"/>',
                                     '<Parameter name="Center x" type="double" value="14500"/>')
        self.refused(text, "nucleation patch", "does not lie on the fault")

    def test_fault_leaving_the_domain(self):
        text = self.planar().replace("{-15000, 0, -1546, 0, 1546, 0, 15000, 0}", "{-15000, 0, -1546, 0, 1546, 0, 25000, 0}")
        self.refused(text, "'fault'", "outside the mesh rectangle")

    def test_fault_on_no_line(self):
        text = self.planar().replace('<ParameterList name="fault">\n      <Parameter name="Static',
                                     '<ParameterList name="falt">\n      <Parameter name="Static')
        self.refused(text, "'falt'", "not a line of the mesh")

    def test_contact_on_a_surface_that_is_no_boundary(self):
        text = self.planar().replace('<ParameterList name="Boundaries">',
                                     '<ParameterList name="Contact"><Parameter name="Surfaces" type="string" '
                                     'value="left, rigth"/></ParameterList>\n  <ParameterList name="Boundaries">')
        self.refused(text, "'rigth'", "Scene->Contact", "is not a boundary of the mesh", "right")

    def test_contact_on_broken_interfaces_without_a_damage_zone(self):
        text = self.planar().replace('<ParameterList name="Boundaries">',
                                     '<ParameterList name="Contact"><Parameter name="Broken interfaces" type="bool" '
                                     'value="true"/></ParameterList>\n  <ParameterList name="Boundaries">')
        self.refused(text, "'Broken interfaces'", "Scene->Contact", "needs a Scene->Damage Zone")

    def test_contact_that_searches_nothing(self):
        text = self.planar().replace('<ParameterList name="Boundaries">',
                                     '<ParameterList name="Contact"></ParameterList>\n  <ParameterList name="Boundaries">')
        self.refused(text, "Scene->Contact", "searches nothing")

    def test_fault_that_would_slip_at_once(self):
        text = self.planar().replace('name="Static friction" type="double" value="0.6"',
                                     'name="Static friction" type="double" value="0.35"')
        text = text.replace('name="Dynamic friction" type="double" value="0.2"',
                            'name="Dynamic friction" type="double" value="0.1"')
        self.refused(text, "would slip at once", "outside the nucleation patch")


class BadDamageZone(InputErrorCase):
    """Damage-zone input: each mistake is named, nothing runs."""

    @staticmethod
    def damage():
        with open(os.path.join(harness.HERE, "..", "..", "input", "planar_s1.0_damage_quick.xml")) as f:
            return f.read()

    def polygon_zone(self, vertices):
        """The damage scene with its band replaced by a polygon zone."""
        text = self.damage().replace('<Parameter name="Shape" type="string" value="band"/>',
                                     '<Parameter name="Shape" type="string" value="polygon"/>\n'
                                     f'    <Parameter name="Polygon" type="Array(double)" value="{{{vertices}}}"/>')
        return text.replace('<Parameter name="Half width" type="double" value="1500"/>', "")

    def test_negative_derived_cohesion_names_its_inputs(self):
        # A nearly isotropic stress: sigma_2 - sigma_1 = 3 MPa is below d_MC (sigma_1 + sigma_2) sin(phi), so the
        # C_II^p that d_MC = 0.45 asks for is negative.
        text = re.sub(r'<ParameterList name="Initial Stress">.*?</ParameterList>',
                      '<ParameterList name="Initial Stress">'
                      '<Parameter name="Sxx" type="double" value="-30e6"/>'
                      '<Parameter name="Syy" type="double" value="-33e6"/></ParameterList>',
                      self.damage(), flags=re.S)
        self.refused(text, "C_II^p derived in Scene->Damage Zone->Interface Law", "not positive",
                     "'Closeness to failure' = 0.45", "'Static friction' = 0.6", "initial stress")

    def test_unknown_law_parameter(self):
        text = self.damage().replace('name="Tensile fracture energy"', 'name="Tensile fracture enrgy"')
        self.refused(text, "'Tensile fracture enrgy'", "Scene->Damage Zone->Interface Law", "Tensile fracture energy")

    def test_zone_holding_no_element(self):
        self.refused(self.polygon_zone("30000, 30000, 31000, 30000, 31000, 31000"), "Scene->Damage Zone",
                     "holds no interface")

    def test_fault_partly_inside_the_zone(self):
        self.refused(self.polygon_zone("-20000, -3000, 0, -3000, 0, 3000, -20000, 3000"), "fault 'fault'",
                     "partly inside Scene->Damage Zone")

    def test_zone_that_would_fail_under_the_initial_stress(self):
        text = self.damage().replace('<Parameter name="Closeness to failure" type="double" value="0.45"/>',
                                     '<Parameter name="Cohesion" type="double" value="2e6"/>')
        self.refused(text, "fails under the initial stress", "C_II^p + f_s sigma_n")


class CommandLine(harness.WorkDirTest):
    def test_help_version_and_usage(self):
        self.assertIn("--check", harness.run_fracas(["--help"], cwd=self.work, check=True).stdout)
        self.assertRegex(harness.run_fracas(["--version"], cwd=self.work, check=True).stdout, r"fracas \d+\.\d+")
        self.assertEqual(harness.run_fracas([], cwd=self.work).returncode, 1)
        self.assertEqual(harness.run_fracas(["--frobnicate", "x.xml"], cwd=self.work).returncode, 1)
        for count in ("abc", "-3", "12x"):
            result = harness.run_fracas(["--stop-after", count, "x.xml"], cwd=self.work)
            self.assertEqual(result.returncode, 1, result.stderr)
            self.assertIn("--stop-after needs a number of steps", result.stderr)

    def test_help_is_fracas_help(self):
        out = harness.run_fracas(["--help"], cwd=self.work, check=True).stdout
        self.assertTrue(out.startswith("usage: fracas"), out[:200])
        self.assertNotIn("Kokkos command line arguments", out)

    def test_each_command_line_mistake_is_named_with_exit_1(self):
        scene = harness.write_scene(self.work, "s.xml", harness.scene_text("features.xml"))
        os.makedirs(os.path.join(self.work, "folder"))
        cases = [(["--stop-after"], "--stop-after needs a number of steps >= 0 after it"),
                 (["-x", scene], "unknown option '-x'"),
                 (["folder"], "the scene file 'folder' is not a file"),
                 (["absent.xml"], "the scene file 'absent.xml' does not exist"),
                 ([scene, scene], "two scene files given")]
        for args, message in cases:
            result = harness.run_fracas(args, cwd=self.work)
            self.assertEqual(result.returncode, 1, (args, result.stderr))
            self.assertIn(message, result.stderr, args)
        self.assertFalse(os.path.exists(os.path.join(self.work, "results")))

    def test_check_prints_the_derived_quantities_and_writes_nothing(self):
        path = harness.write_scene(self.work, "s.xml", harness.scene_text("features.xml"))
        out = harness.run_fracas(["--check", path], cwd=self.work, check=True).stdout
        for word in ("elements", "min quality", "stable dt", "time step", "steps", "edge length"):
            self.assertIn(word, out)
        self.assertFalse(os.path.exists(os.path.join(self.work, "results")))


if __name__ == "__main__":
    harness.main()
