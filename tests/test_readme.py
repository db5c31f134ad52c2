"""README.md stays true: its C and Python examples compile and give the right answers."""
import math
import os
import re
import shutil
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
README = open(os.path.join(ROOT, "README.md")).read()


def blocks(lang):
    return re.findall(rf"```{lang}\n(.*?)```", README, flags=re.S)


def test_readme_names_the_two_commands():
    assert "make test" in README and "make report" in README


def test_python_examples_run():
    namespace = {}
    for code in blocks("python"):
        exec(compile(code, "README.md", "exec"), namespace)
    assert abs(namespace["E"] - (math.pi + 2 * math.pi / 3)) < 0.01
    assert namespace["res"].passed
    assert namespace["pdf"].shape == (1024,) and (namespace["pdf"] > 0).all()


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler")
def test_c_example_compiles_warning_free_and_runs(tmp_path):
    (code,) = [b for b in blocks("c") if "irradiance" in b]
    src = tmp_path / "example.c"
    src.write_text(code + '\n#include <stdio.h>\nint main(void) { printf("%.17g\\n", irradiance(1000)); return 0; }\n')
    exe = tmp_path / "example"
    subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-Wdouble-promotion",
                    "-I", os.path.join(ROOT, "csrc"), str(src), "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout
    assert abs(float(out) - math.pi) < 1e-5  # cosine sampling of a uniform sky: zero variance


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler")
def test_c_triangle_light_example_compiles_warning_free_and_matches_lambert(tmp_path):
    """The README's spherical-triangle example: prepared once, sampled by a lattice, equal
    to Lambert's closed form for a triangle light."""
    from mcwarp import report
    (code,) = [b for b in blocks("c") if "triangle_light" in b]
    verts = report._polygon_light("triangle", 2.0)
    args = ", ".join("mcw_make_vec3_f64(%r, %r, %r)" % tuple(float(c) for c in v) for v in verts)
    src = tmp_path / "light.c"
    src.write_text(code + '\n#include <stdio.h>\nint main(void) { printf("%.17g\\n", triangle_light('
                   + args + ', 100000)); return 0; }\n')
    exe = tmp_path / "light"
    subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-Wdouble-promotion",
                    "-I", os.path.join(ROOT, "csrc"), str(src), "-lm", "-o", str(exe)], check=True)
    out = float(subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout)
    exact = report._lambert_irradiance(verts, 1.0)
    assert math.isfinite(out) and abs(out / exact - 1) < 1e-4, (out, exact)
