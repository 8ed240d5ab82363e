#!/usr/bin/env python3
"""Writes tests/data/bad_config/*.yaml: copies of config/bo105.yaml with exactly one defect each.

Re-run after editing config/bo105.yaml (tests/cli checks the message each copy produces).
Usage: tools/make_bad_configs.py   (from anywhere; standard library only)
"""
import os
import pathlib

root = pathlib.Path(__file__).resolve().parent.parent
src = (root / "config/bo105.yaml").read_text()

# name -> (text to replace, replacement); None = cut the file before the `controls:` section.
CASES = {
    "negative_mass": ("  mass_kg: 2200.0", "  mass_kg: -2200.0"),
    "inertia_not_positive_definite": ("  Ixz_kg_m2: 660.0", "  Ixz_kg_m2: 3000.0"),
    "inertia_triangle_inequality": ("  Izz_kg_m2: 4099.0", "  Izz_kg_m2: 9000.0"),
    "cutout_beyond_radius": ("  root_cutout_m: 1.08 ", "  root_cutout_m: 5.00 "),
    "unknown_key": ("  radius_m: 4.91                   # [H][C]\n  chord_m: 0.27",
                    "  radus_m: 4.91                    # [H][C]\n  chord_m: 0.27"),
    "missing_key": ("  radius_m: 0.95                   # [H][C]\n", ""),
    "wrong_type": ("  n_blades: 4                      # [H][C]", "  n_blades: four                   # [H][C]"),
    "non_integer_blades": ("  n_blades: 4                      # [H][C]", "  n_blades: 4.5                    # [H][C]"),
    "nan_value": ("  chord_m: 0.27                    # [H][C]", "  chord_m: .nan                    # [H][C]"),
    "infinite_value": ("  omega_rad_s: 44.4 ", "  omega_rad_s: .inf "),
    "bad_choice": ("  rotation: counterclockwise_from_above", "  rotation: sideways"),
    "not_unit_vector": ("thrust_axis_body: {x: 0.0, y: 1.0, z: 0.0}", "thrust_axis_body: {x: 0.0, y: 2.0, z: 0.0}"),
    "yaml_syntax": ("  altitude_m: 0.0 ", "  altitude_m: [0.0 "),
    "list_element_text": ("X_N_vs_alpha_rad: [-580.6, -454.0, 6.2, 4648.9]",
                          "X_N_vs_alpha_rad: [-580.6, minus454, 6.2, 4648.9]"),
    "missing_section": None,
    "supersonic_tip": ("  omega_rad_s: 44.4 ", "  omega_rad_s: 80.0 "),
    "fuselage_wake_zero_weight": ("z: -0.26}, weight: 1.15}", "z: -0.26}, weight: 0.0}"),
    # issue 18: silently accepted files
    "duplicate_key": ("  mass_kg: 2200.0\n", "  mass_kg: 2200.0\n  mass_kg: 2300.0\n"),
    "second_document": "append:---\nname: another_aircraft\n",
    "lcm_ttl_text": [('  lcm_url: "udpm://239.255.76.67:7667?ttl=0"', '  lcm_url: "udpm://239.255.76.67:7667?ttl=abc"')],
    "garbage_mesh": [("  mesh: ../meshes/bo105_fuselage.obj ", "  mesh: garbage_mesh.obj             ")],
    # a valid file whose rotor-plane operator (200 x 3600 nodes x 181 skews) needs about 3.2 GB: over the 2 GB limit
    "huge_fuselage_grid": [("    n_radial: 20 ", "    n_radial: 200"), ("    n_azimuth: 72 ", "    n_azimuth: 3600"),
                           ("    n_skew: 19 ", "    n_skew: 181")],
}
# Copies that must pass every check but one keep the shipped files: their relative paths are rewritten from
# tests/data/bad_config/ (bad_config is two levels below the root, config/ one).
RELOCATE = [("  mesh: ../meshes/", "  mesh: ../../../meshes/"), ("  blade_airfoil_file: airfoils/", "  blade_airfoil_file: ../../../config/airfoils/")]

out = root / "tests/data/bad_config"
out.mkdir(parents=True, exist_ok=True)
for name, change in CASES.items():
    if change is None:
        text = src[: src.index("\ncontrols:")] + "\n"
    elif isinstance(change, str):
        text = src + change[len("append:"):]
    elif isinstance(change, list):
        text = src
        for old, new in change:
            if old not in text:
                raise SystemExit(f"make_bad_configs: '{old.strip()}' no longer in config/bo105.yaml (case {name})")
            text = text.replace(old, new, 1)
        for old, new in RELOCATE:  # the mesh line may have been replaced by the case itself
            text = text.replace(old, new, 1)
    else:
        old, new = change
        if old not in src:
            raise SystemExit(f"make_bad_configs: '{old.strip()}' no longer in config/bo105.yaml (case {name})")
        text = src.replace(old, new, 1)
    header = f"# Malformed copy of config/bo105.yaml for tests/cli ({name.replace('_', ' ')}); made by tools/make_bad_configs.py\n"
    (out / f"{name}.yaml").write_text(header + text)
# The mesh of garbage_mesh.yaml: bytes that are no mesh format (fixed, so the message is too).
(out / "garbage_mesh.obj").write_bytes(b"this is not a mesh\n" + bytes(range(256)) * 4)
print(f"wrote {len(CASES)} files to {os.path.relpath(out)}")
