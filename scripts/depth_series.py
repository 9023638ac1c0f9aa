#!/usr/bin/env python3
"""Generates the depth series of Okubo et al. (section "Depth", docs/physics.md): the quick planar
S = 1.0 damage scene (input/planar_s1.0_damage_quick.xml) at depths z = 2..10 km, non-dimensionalised by R0.

Physics.  The initial stress follows the depth (the scene's Initial Stress, Type depth), computed exactly as
fracas does (src/fracas/Material.cpp, stressFromDepth):
    sigma_yy0 = -(rho - rho_w) g z,  sigma_xy0 = (f_s + S f_d) / (1 + S) (-sigma_yy0),
    sigma_xx0 = (1 - 2 sigma_xy0 / (tan(2 psi) sigma_yy0)) sigma_yy0,
with rho the Material's Density, and psi, f_s, f_d, rho_w, g, S those of the Initial Stress list (fracas'
defaults where the scene leaves them out).  The fault has a constant fracture energy G_IIC (3 MJ/m^2), so
    D_c(z) = 2 G / ((f_s - f_d)(-sigma_yy0(z))),
    R0(z)  = 9 pi / (16 (1 - nu)) mu G / ((f_s - f_d)(-sigma_yy0(z)))^2    (docs/physics.md),
with f_s, f_d of the fault; R0 falls from 1194 m at 2 km to 48 m at 10 km.  Every length of the scene (domain,
fault points, nucleation patch, element sizes, Growth distance, damage-zone Half width or Polygon) and every
time (End time, Output interval, fault Output interval, Stiffness damping, Trace interval, Checkpoint interval)
is multiplied by k(z) = R0(z) / R0(z_base), so the models are the same in units of R0 and R0 / c_s (same mesh up
to scale, same number of elements and of time steps).  The off-fault Interface Law is kept as in the base
scene (C_I^p = 8 MPa, G_IC, G_IIC, D_c = 1 mm; Closeness to failure 0.45, so C_II^p follows the stress at each
depth automatically); it is not scaled.

Usage: depth_series.py [--out DIR] [--depths 2,3,...] [--base SCENE.xml] [--G J_PER_M2] [--check FRACAS]
  writes DIR/planar_s1.0_damage_z{z}km.xml (default DIR: input/depth_series/) and prints a table of z,
  sigma_n, D_c, R0, k and the estimated numbers of elements, interfaces and steps.  With --check FRACAS it also
  runs `FRACAS --check` on each file and adds the R0, elements, interfaces and steps it prints (and the
  difference of its R0 from the one computed here).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BASE = os.path.join(ROOT, "input", "planar_s1.0_damage_quick.xml")
# fracas --check of the base scene (input/planar_s1.0_damage_quick.xml): the mesh and the step count are the same
# at every depth up to scale, so these are the estimates for every file of the series.
BASE_COUNTS = {"elements": 4374, "interfaces": 3256, "steps": 21626}

# fracas' defaults (src/fracas/Material.cpp, packages/faults): used where the scene does not give a value
MATERIAL_DEFAULTS = {"Density": 2700.0, "Young's modulus": 75e9, "Poisson's ratio": 0.25}
STRESS_DEFAULTS = {"Psi": 60.0, "Static friction": 0.6, "Dynamic friction": 0.2, "Water density": 1000.0,
                   "Gravity": 9.8}

LENGTHS = {  # (list path from Scene, parameter) -> scaled as a length
    ("Mesh", "x min"), ("Mesh", "x max"), ("Mesh", "y min"), ("Mesh", "y max"), ("Mesh", "Element size"),
    ("Mesh", "Fine element size"), ("Mesh", "Growth distance"), ("Damage Zone", "Half width"),
}
TIMES = {("Time", "End time"), ("Output", "Interval"), ("Elasticity", "Stiffness damping"),
         ("Damage Zone", "Trace interval"), ("Checkpoint", "Interval")}


def stress_from_depth(depth, s_ratio, psi_degrees, static_friction, dynamic_friction, rock_density, water_density,
                      gravity):
    """Replicates fracas::stressFromDepth (src/fracas/Material.cpp): (sxx, syy, sxy) in Pa, tension positive."""
    syy = -(rock_density - water_density) * gravity * depth
    sxy = (static_friction + s_ratio * dynamic_friction) / (1.0 + s_ratio) * (-syy)
    psi = psi_degrees * math.pi / 180.0
    sxx = (1.0 - 2.0 * sxy / (math.tan(2.0 * psi) * syy)) * syy
    return sxx, syy, sxy


def sublist(element, name):
    for child in element:
        if child.tag == "ParameterList" and child.get("name") == name:
            return child
    return None


def parameter(element, name):
    for child in element:
        if child.tag == "Parameter" and child.get("name") == name:
            return child
    return None


def value(element, name, default=None):
    p = parameter(element, name) if element is not None else None
    if p is None:
        if default is None:
            raise SystemExit(f"missing parameter '{name}'")
        return default
    return float(p.get("value"))


def fmt(x):
    """A double for the XML: short, exact enough (9 significant digits)."""
    return f"{x:.9g}"


def scale_array(p, k):
    numbers = [float(v) for v in p.get("value").strip().strip("{}").split(",")]
    p.set("value", "{" + ", ".join(fmt(k * v) for v in numbers) + "}")


class Base:
    """The base scene and what the series needs from it."""

    def __init__(self, path):
        self.path = path
        parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))
        self.tree = ET.parse(path, parser=parser)
        scene = self.tree.getroot()
        material = sublist(scene, "Material")
        self.rho = value(material, "Density", MATERIAL_DEFAULTS["Density"])
        E = value(material, "Young's modulus", MATERIAL_DEFAULTS["Young's modulus"])
        self.nu = value(material, "Poisson's ratio", MATERIAL_DEFAULTS["Poisson's ratio"])
        self.mu = E / (2.0 * (1.0 + self.nu))
        self.c_s = math.sqrt(self.mu / self.rho)
        stress = sublist(scene, "Initial Stress")
        if stress is None or parameter(stress, "Type") is None or parameter(stress, "Type").get("value") != "depth":
            raise SystemExit(f"{path}: the series needs 'Initial Stress' of Type depth")
        self.depth = value(stress, "Depth")
        self.stress = {k: value(stress, k, d) for k, d in STRESS_DEFAULTS.items()}
        self.stress["S ratio"] = value(stress, "S ratio")
        faults = sublist(scene, "Faults")
        self.faults = [f for f in faults if f.tag == "ParameterList"]
        if len(self.faults) != 1:
            raise SystemExit(f"{path}: the series expects exactly one fault")
        self.fs = value(self.faults[0], "Static friction", 0.6)
        self.fd = value(self.faults[0], "Dynamic friction", 0.2)

    def sigma(self, z):
        s = self.stress
        return stress_from_depth(z, s["S ratio"], s["Psi"], s["Static friction"], s["Dynamic friction"], self.rho,
                                 s["Water density"], s["Gravity"])

    def scales(self, z, G):
        """(sigma_n, tau0, D_c, R0, L_c) at depth z for the fault's constant fracture energy G."""
        _, syy, sxy = self.sigma(z)
        sn = -syy
        dc = 2.0 * G / ((self.fs - self.fd) * sn)
        r0 = 9.0 * math.pi / (16.0 * (1.0 - self.nu)) * self.mu * G / ((self.fs - self.fd) * sn) ** 2
        tau_p, tau_r = self.fs * sn, self.fd * sn
        lc = 2.0 * self.mu * dc * (tau_p - tau_r) / (math.pi * (sxy - tau_r) ** 2)
        return sn, sxy, dc, r0, lc


def generate(base, z, G, out_dir):
    sn, tau0, dc, r0, lc = base.scales(z, G)
    r0_base = base.scales(base.depth, G)[3]
    k = r0 / r0_base
    tree = ET.parse(base.path, parser=ET.XMLParser(target=ET.TreeBuilder(insert_comments=True)))
    scene = tree.getroot()
    km = f"{z / 1e3:g}"
    name = f"planar_s1.0_damage_z{km}km"
    parameter(scene, "Name").set("value", name)
    for (list_name, pname) in LENGTHS | TIMES:
        lst = sublist(scene, list_name)
        p = parameter(lst, pname) if lst is not None else None
        if p is not None:
            p.set("value", fmt(k * float(p.get("value"))))
    zone = sublist(scene, "Damage Zone")
    if zone is not None and parameter(zone, "Polygon") is not None:
        scale_array(parameter(zone, "Polygon"), k)
    for line in sublist(sublist(scene, "Mesh"), "Lines"):
        if line.tag == "ParameterList":
            scale_array(parameter(line, "Points"), k)
    parameter(sublist(scene, "Initial Stress"), "Depth").set("value", fmt(z))
    fault = [f for f in sublist(scene, "Faults") if f.tag == "ParameterList"][0]
    parameter(fault, "Dc").set("value", fmt(dc))
    if parameter(fault, "Output interval") is not None:
        p = parameter(fault, "Output interval")
        p.set("value", fmt(k * float(p.get("value"))))
    nucleation = sublist(fault, "Nucleation")
    if nucleation is not None:
        for pname in ("Center x", "Center y", "Length"):
            p = parameter(nucleation, pname)
            if p is not None:
                p.set("value", fmt(k * float(p.get("value"))))
    law = sublist(zone, "Interface Law") if zone is not None else None
    if law is not None:  # say in the file that the off-fault law is the base scene's, unscaled
        note = ET.Comment(" The off-fault Interface Law is that of the base scene, not scaled with depth: C_I^p, "
                          "G_IC, G_IIC and the off-fault D_c are the same at every depth; with Closeness to "
                          "failure 0.45, C_II^p follows the stress at this depth automatically. ")
        note.tail = law.text
        law.insert(0, note)

    sxx, syy, sxy = base.sigma(z)
    header = (
        f"<!-- Depth series (Okubo et al., docs/physics.md), z = {km} km: the quick planar S = 1.0 scene with\n"
        f"     off-fault damage ({os.path.relpath(base.path, ROOT)}, at {base.depth / 1e3:g} km) moved to {km} km depth "
        f"with a constant\n"
        f"     fault fracture energy G_IIC = {G / 1e6:g} MJ/m^2, written by scripts/depth_series.py.\n"
        f"     Initial stress (fracas stressFromDepth): sigma_yy0 = {syy / 1e6:.4g} MPa, sigma_xy0 = {sxy / 1e6:.4g} MPa,\n"
        f"     sigma_xx0 = {sxx / 1e6:.4g} MPa; sigma_n = {sn / 1e6:.4g} MPa, tau0 = {tau0 / 1e6:.4g} MPa.\n"
        f"     Fault: D_c = 2 G / ((f_s - f_d) sigma_n) = {dc:.5g} m, R0 = {r0:.5g} m, L_c = {lc:.5g} m, "
        f"R0 / c_s = {r0 / base.c_s * 1e3:.4g} ms.\n"
        f"     Every length (domain, fault, nucleation patch, element sizes, Growth distance, damage-zone Half width)\n"
        f"     and every time (End time, Output interval, fault Output interval, Stiffness damping) is the base scene's\n"
        f"     times k = R0(z) / R0({base.depth / 1e3:g} km) = {k:.6g}, so the model is the same in units of R0 and "
        f"R0 / c_s\n"
        f"     (same mesh up to scale: about {BASE_COUNTS['elements']} triangles, {BASE_COUNTS['interfaces']} "
        f"interfaces, {BASE_COUNTS['steps']} steps).\n"
        f"     The off-fault Interface Law is kept as in the base scene (Closeness to failure 0.45, so C_II^p follows\n"
        f"     the stress at this depth automatically; C_I^p, G_IC, G_IIC and the off-fault D_c are not scaled).\n"
        f"     Without damage (the paper's convention): the same scene with 'Tensile strength' and 'Cohesion' set to\n"
        f"     1e12 Pa in the Interface Law. -->\n")
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, f"{name}.xml")
    body = ET.tostring(scene, encoding="unicode")
    with open(path, "w") as f:
        f.write(header + body + "\n")
    return path, {"z": z, "sigma_n": sn, "tau0": tau0, "D_c": dc, "R0": r0, "L_c": lc, "k": k}


def check(binary, path):
    run = subprocess.run([binary, "--check", path], capture_output=True, text=True, cwd=ROOT)
    if run.returncode != 0:
        raise SystemExit(f"{binary} --check {path} failed:\n{run.stdout}{run.stderr}")
    text = run.stdout

    def grab(pattern):
        m = re.search(pattern, text, re.M)
        return float(m.group(1)) if m else float("nan")

    return {"R0": grab(r"^\s+R0\s+([0-9.eE+-]+) m"), "elements": grab(r"^elements\s+(\d+)"),
            "interfaces": grab(r"^damage zone\s+(\d+) cohesive"), "steps": grab(r"^steps\s+(\d+)"),
            "dt": grab(r"^time step\s+([0-9.eE+-]+) s")}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=os.path.join(ROOT, "input", "depth_series"))
    parser.add_argument("--depths", default="2,3,4,5,6,7,8,9,10", help="km, comma separated")
    parser.add_argument("--base", default=BASE)
    parser.add_argument("--G", type=float, default=3e6, help="fault fracture energy G_IIC [J/m^2] (default 3e6)")
    parser.add_argument("--check", metavar="FRACAS", help="run FRACAS --check on each file and compare")
    args = parser.parse_args(argv)
    base = Base(args.base)
    depths = [float(d) * 1e3 for d in args.depths.split(",") if d.strip()]

    columns = f"{'z km':>5} {'sigma_n MPa':>11} {'tau0 MPa':>9} {'D_c m':>8} {'R0 m':>8} {'L_c m':>8} {'k':>8} " \
              f"{'elements':>8} {'interf.':>7} {'steps':>6}"
    if args.check:
        columns += f" | {'check R0':>9} {'diff':>7} {'elements':>8} {'interf.':>7} {'steps':>6} {'dt ms':>7}"
    print(columns)
    worst = 0.0
    for z in depths:
        path, row = generate(base, z, args.G, args.out)
        line = (f"{z / 1e3:5g} {row['sigma_n'] / 1e6:11.3f} {row['tau0'] / 1e6:9.3f} {row['D_c']:8.4f} "
                f"{row['R0']:8.1f} {row['L_c']:8.1f} {row['k']:8.5f} {BASE_COUNTS['elements']:8d} "
                f"{BASE_COUNTS['interfaces']:7d} {BASE_COUNTS['steps']:6d}")
        if args.check:
            c = check(args.check, path)
            diff = c["R0"] / row["R0"] - 1.0
            worst = max(worst, abs(diff))
            line += (f" | {c['R0']:9.1f} {100 * diff:+6.2f}% {c['elements']:8.0f} {c['interfaces']:7.0f} "
                     f"{c['steps']:6.0f} {c['dt'] * 1e3:7.4f}")
        print(line)
    print(f"files in {os.path.relpath(args.out, os.getcwd())}/")
    if args.check:
        print(f"largest |R0 (fracas --check) / R0 (here) - 1| = {100 * worst:.3f} %")
        if worst > 0.01:
            sys.exit(1)


if __name__ == "__main__":
    main()
