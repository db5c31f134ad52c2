"""mcwarp as an installed C library: `make install` into a temporary prefix, then a small
program built against it by pkg-config, by CMake (find_package(mcwarp CONFIG)) and by a
plain -I csrc of the source tree, as C99, C11, C++11 and C++17; each program runs and
prints a cosine-hemisphere sample (unit length, pdf = cos/pi > 0) from the compiled batch
API, which must equal the header-only scalar function bit for bit.  Also: DESTDIR staging,
`make uninstall`, the shared library's soname and links, the version from one place, and
every public header compiled as C++ (C++11 to C++20, extern "C", no hex floats)."""
import glob
import math
import os
import re
import shutil
import subprocess

import pytest

import mcwarp

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSRC = os.path.join(ROOT, "csrc")
MODULES = "cosine disk"  # a subset: the installed library must hold just these
NEEDS = [t for t in ("make", "cc", "c++", "pkg-config", "cmake") if shutil.which(t) is None]
# A user's machine without these tools skips the file; CI (.ci/run sets MCWARP_CI=1 and
# installs them) must run it, so there a missing tool is a failure, not a skip.
if NEEDS and os.environ.get("MCWARP_CI"):
    raise RuntimeError(f"tests/test_install.py needs {NEEDS} in CI (.ci/run installs them)")
pytestmark = pytest.mark.skipif(bool(NEEDS), reason=f"missing tools: {NEEDS}")

PROGRAM = r"""
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "mcwarp/batch.h"
#include "mcwarp/cosine.h"

int main(void) {
    double u[2] = {0.25, 0.75}, w[3] = {0, 0, 0}, pdf = 0;
    mcw_vec2_f64 uv;
    mcw_vec3_f64 ws;
    int st = mcw_square_to_cosine_hemisphere_f64_n(1, u, w);
    int st_pdf = mcw_square_to_cosine_hemisphere_pdf_f64_n(1, w, &pdf);
    uv.x = u[0];
    uv.y = u[1];
    ws = mcw_square_to_cosine_hemisphere_f64(uv);
    printf("version %s %s\n", mcw_version(), MCW_VERSION_STRING);
    printf("status %d %d\n", st, st_pdf);
    printf("sample %.17g %.17g %.17g %.17g\n", w[0], w[1], w[2], pdf);
    printf("scalar_equal %d\n", memcmp(&ws.x, &w[0], sizeof(double)) == 0 &&
                                 memcmp(&ws.z, &w[2], sizeof(double)) == 0);
    printf("param %s\n", mcw_status_string(MCW_ERR_PARAM - 0));
    return 0;
}
"""

# Header-only use: no library at all, only libm.
HEADER_ONLY = r"""
#include <stdio.h>
#include "mcwarp/cosine.h"
int main(void) {
    mcw_vec2_f64 uv;
    mcw_vec3_f64 w;
    uv.x = 0.25;
    uv.y = 0.75;
    w = mcw_square_to_cosine_hemisphere_f64(uv);
    printf("sample %.17g %.17g %.17g %.17g\n", w.x, w.y, w.z, mcw_square_to_cosine_hemisphere_pdf_f64(w));
    return 0;
}
"""

CMAKELISTS = """
cmake_minimum_required(VERSION 3.14)
project(mcwarp_consumer LANGUAGES C CXX)
find_package(mcwarp 0.1 CONFIG REQUIRED)
add_executable(app_c99 main.c)
set_target_properties(app_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(app_c99 PRIVATE mcwarp::mcwarp)
add_executable(app_c11 main.c)
set_target_properties(app_c11 PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(app_c11 PRIVATE mcwarp::mcwarp_static)
add_executable(app_cxx17 main.cpp)
set_target_properties(app_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(app_cxx17 PRIVATE mcwarp::mcwarp)
add_executable(app_headers headers.c)
set_target_properties(app_headers PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(app_headers PRIVATE mcwarp::headers)
file(WRITE "${CMAKE_BINARY_DIR}/found.txt" "${mcwarp_VERSION};${mcwarp_MODULES}")
"""

CWARN = ["-Wall", "-Wextra", "-pedantic-errors", "-Werror", "-Wdouble-promotion"]


def version():
    text = open(os.path.join(CSRC, "mcwarp", "common.h")).read()
    return ".".join(re.search(rf"^#define MCW_VERSION_{k} (\d+)$", text, re.M).group(1)
                    for k in ("MAJOR", "MINOR", "PATCH"))


def run(cmd, **kw):
    res = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert res.returncode == 0, f"{cmd}\n{res.stdout}\n{res.stderr}"
    return res.stdout


def check_output(out):
    """The program's lines: right version, OK statuses, a unit vector with pdf = z/pi > 0."""
    lines = dict(line.split(" ", 1) for line in out.strip().splitlines())
    assert lines["version"].split() == [version(), version()]
    assert lines["status"].split() == ["0", "0"]
    x, y, z, pdf = map(float, lines["sample"].split())
    assert abs(math.sqrt(x * x + y * y + z * z) - 1) < 1e-12 and z > 0
    assert pdf > 0 and abs(pdf - z / math.pi) < 1e-12
    assert lines["scalar_equal"] == "1"
    assert "'exponent'" in lines["param"]
    return x, y, z, pdf


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """One `make install` (its own build directory) into a fresh prefix."""
    tmp = tmp_path_factory.mktemp("install")
    prefix, build = tmp / "prefix", tmp / "build"
    run(["make", "-C", ROOT, "--no-print-directory", "install", f"PREFIX={prefix}",
         f"BUILD={build}", f"MODULES={MODULES}"])
    return tmp, prefix, build


def test_install_layout_soname_and_module_subset(installed):
    tmp, prefix, build = installed
    lib, v = prefix / "lib", version()
    major = v.split(".")[0]
    assert sorted(os.listdir(prefix / "include" / "mcwarp")) == sorted(
        os.listdir(os.path.join(CSRC, "mcwarp")))
    assert (prefix / "include" / "mcwarp" / "impl" / "prec_begin.h").is_file()
    assert os.readlink(lib / "libmcwarp.so") == f"libmcwarp.so.{major}"
    assert os.readlink(lib / f"libmcwarp.so.{major}") == f"libmcwarp.so.{v}"
    assert (lib / f"libmcwarp.so.{v}").is_file() and (lib / "libmcwarp.a").is_file()
    dyn = run(["readelf", "-d", str(lib / f"libmcwarp.so.{v}")])
    assert f"Library soname: [libmcwarp.so.{major}]" in dyn
    for name in ("libmcwarp.a", f"libmcwarp.so.{v}"):
        syms = run(["nm", "-g", "--defined-only", str(lib / name)])
        assert "mcw_square_to_cosine_hemisphere_f64_n" in syms and "mcw_square_to_uniform_disk_f64_n" in syms
        assert "mcw_square_to_phong_lobe_f64_n" not in syms, f"{name} holds a module not in MODULES"
    assert f"Version: {v}" in (lib / "pkgconfig" / "mcwarp.pc").read_text()


def test_pkg_config_c99_c11_cxx11_cxx17(installed, tmp_path):
    _, prefix, _ = installed
    env = dict(os.environ, PKG_CONFIG_PATH=str(prefix / "lib" / "pkgconfig"))
    assert run(["pkg-config", "--modversion", "mcwarp"], env=env).strip() == version()
    flags = run(["pkg-config", "--cflags", "--libs", "mcwarp"], env=env).split()
    assert f"-I{prefix}/include" in flags and "-lmcwarp" in flags and "-lm" in flags
    (tmp_path / "main.c").write_text(PROGRAM)
    (tmp_path / "main.cpp").write_text(PROGRAM)
    samples = set()
    for cc, std, src in (("cc", "c99", "main.c"), ("cc", "c11", "main.c"),
                         ("c++", "c++11", "main.cpp"), ("c++", "c++17", "main.cpp")):
        exe = tmp_path / f"app_{std}"
        run([cc, f"-std={std}", *CWARN, str(tmp_path / src), *flags,
             f"-Wl,-rpath,{prefix}/lib", "-o", str(exe)])
        samples.add(check_output(run([str(exe)])))
    assert len(samples) == 1  # the same bits from C and C++


def test_cmake_package(installed, tmp_path):
    _, prefix, _ = installed
    src, bld = tmp_path / "src", tmp_path / "bld"
    src.mkdir()
    (src / "CMakeLists.txt").write_text(CMAKELISTS)
    (src / "main.c").write_text(PROGRAM)
    (src / "main.cpp").write_text(PROGRAM)
    (src / "headers.c").write_text(HEADER_ONLY)
    run(["cmake", "-S", str(src), "-B", str(bld), f"-DCMAKE_PREFIX_PATH={prefix}",
         "-DCMAKE_C_FLAGS=" + " ".join(CWARN), "-DCMAKE_CXX_FLAGS=" + " ".join(CWARN)])
    run(["cmake", "--build", str(bld), "-j", "2"])
    assert (bld / "found.txt").read_text() == f"{version()};{MODULES}"
    samples = {check_output(run([str(bld / app)])) for app in ("app_c99", "app_c11", "app_cxx17")}
    assert len(samples) == 1
    # the header-only target links no mcwarp library, and gives the same sample
    assert "libmcwarp" not in run(["readelf", "-d", str(bld / "app_headers")])
    x, y, z, pdf = map(float, run([str(bld / "app_headers")]).split()[1:])
    assert (x, y, z, pdf) in samples
    # a version this installation does not satisfy is refused
    (src / "CMakeLists.txt").write_text(CMAKELISTS.replace("mcwarp 0.1 CONFIG", "mcwarp 99.0 CONFIG"))
    res = subprocess.run(["cmake", "-S", str(src), "-B", str(tmp_path / "bld99"),
                          f"-DCMAKE_PREFIX_PATH={prefix}"], capture_output=True, text=True)
    assert res.returncode != 0 and "mcwarp" in res.stderr


def test_source_tree_include_c99_c11_cxx17(installed, tmp_path):
    """-I csrc with the module sources compiled in (C), or linked as the static library (C++)."""
    _, _, build = installed
    (tmp_path / "main.c").write_text(PROGRAM)
    (tmp_path / "main.cpp").write_text(PROGRAM)
    for std in ("c99", "c11"):
        exe = tmp_path / f"app_{std}"
        run(["cc", f"-std={std}", *CWARN, "-I", CSRC, str(tmp_path / "main.c"),
             *(os.path.join(CSRC, f"{m}.c") for m in ("cosine", "registry")), "-lm", "-o", str(exe)])
        check_output(run([str(exe)]))
    for std in ("c++11", "c++17"):
        exe = tmp_path / f"app_{std}"
        run(["c++", f"-std={std}", *CWARN, "-I", CSRC, str(tmp_path / "main.cpp"),
             str(build / "libmcwarp.a"), "-lm", "-o", str(exe)])
        check_output(run([str(exe)]))


def test_destdir_staging_and_uninstall(installed, tmp_path):
    _, _, build = installed
    stage, prefix = tmp_path / "stage", "/opt/mcwarp-test"
    args = ["make", "-C", ROOT, "--no-print-directory", f"PREFIX={prefix}", f"DESTDIR={stage}",
            f"BUILD={build}", f"MODULES={MODULES}"]
    run(args + ["install"])
    root = stage / prefix.lstrip("/")
    files = sorted(p for p in glob.glob(f"{stage}/**", recursive=True) if not os.path.isdir(p))
    assert files and all(p.startswith(str(root) + "/") for p in files)
    pc = (root / "lib" / "pkgconfig" / "mcwarp.pc").read_text()
    assert f"prefix={prefix}\n" in pc and str(stage) not in pc  # DESTDIR never leaks into files
    cfg = (root / "lib" / "cmake" / "mcwarp" / "mcwarpConfig.cmake").read_text()
    assert f"{prefix}/include" in cfg and str(stage) not in cfg
    (root / "lib" / "other.txt").write_text("not mcwarp's")  # uninstall must leave this alone
    run(args + ["uninstall"])
    left = sorted(os.path.relpath(p, root) for p in glob.glob(f"{root}/**", recursive=True)
                  if not os.path.isdir(p) or os.path.islink(p))
    assert left == ["lib/other.txt"], left
    assert not (root / "include" / "mcwarp").exists() and not (root / "lib" / "cmake" / "mcwarp").exists()


@pytest.mark.parametrize("cxx", ["g++", "clang++"])
def test_headers_compile_as_cxx(cxx, tmp_path):
    """Every public header in one C++ translation unit, C++11 to C++20, strict; and each
    header alone as C++11 (no hex floats, no C-only constructs)."""
    if shutil.which(cxx) is None:
        pytest.skip(f"{cxx} not installed")
    headers = sorted(os.path.basename(h) for h in glob.glob(os.path.join(CSRC, "mcwarp", "*.h")))
    src = tmp_path / "all.cpp"
    src.write_text("".join(f'#include "mcwarp/{h}"\n' for h in headers) + "int main() { return 0; }\n")
    for std in ("c++11", "c++14", "c++17", "c++20"):
        run([cxx, f"-std={std}", "-Wall", "-Wextra", "-pedantic-errors", "-Werror", "-I", CSRC,
             "-fsyntax-only", str(src)])
    if cxx == "g++":
        for h in headers:
            one = tmp_path / "one.cpp"
            one.write_text(f'#include "mcwarp/{h}"\n')
            run([cxx, "-std=c++11", "-Wall", "-Wextra", "-pedantic-errors", "-Werror", "-I", CSRC,
                 "-fsyntax-only", str(one)])


def test_version_from_one_place():
    """common.h's MCW_VERSION_* is the C library's mcw_version(), mcwarp.__version__ and
    the installed package's metadata version (setup.py reads the header)."""
    from importlib import metadata
    from mcwarp._mcwarp import ffi, lib
    assert ffi.string(lib.mcw_version()).decode() == version()
    assert mcwarp.__version__ == version()
    assert metadata.version("mcwarp") == version()
    pyproject = open(os.path.join(ROOT, "pyproject.toml")).read()
    assert 'dynamic = ["version"]' in pyproject and not re.search(r"^version\s*=", pyproject, re.M)


def test_every_status_has_a_string():
    """Each enumerator of mcwarp/status.h gets its own sentence (not the generic one)."""
    from mcwarp._mcwarp import ffi, lib
    text = open(os.path.join(CSRC, "mcwarp", "status.h")).read()
    codes = {name: int(val) for name, val in re.findall(r"(MCW_\w+) = (-?\d+)", text)}
    assert len(codes) >= 10
    generic = ffi.string(lib.mcw_status_string(-999)).decode()
    seen = set()
    for name, code in codes.items():
        s = ffi.string(lib.mcw_status_string(code)).decode()
        if name == "MCW_ERR_PARAM":
            assert s.startswith("parameter 'exponent'")  # id 0
        assert s != generic and s not in seen, name
        seen.add(s)
