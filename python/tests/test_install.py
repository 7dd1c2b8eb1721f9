"""`cmake --install` into a temporary prefix, then use what it installed: the executable (and its
viewer files), the CMake package from a tiny consumer project, the pkg-config file and the Python
module."""
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import sysconfig
import urllib.request

import pytest

from conftest import SOURCE_DIR

BUILD_DIR = pathlib.Path(os.environ.get("PARTSYNTH_BUILD_DIR", SOURCE_DIR / "build"))
SITE = f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"


def run(*args, **kw):
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)
    assert p.returncode == 0, f"{' '.join(map(str, args))} failed ({p.returncode}):\n{p.stdout}\n{p.stderr}"
    return p


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    p = tmp_path_factory.mktemp("prefix")
    run("cmake", "--install", BUILD_DIR, "--prefix", p)
    return p


def test_installed_layout(prefix):
    for f in ["bin/partsynth", "include/partsynth/store/database.h", "lib/libpartsynth_core.a",
              "lib/cmake/partsynth/partsynthConfig.cmake", "lib/pkgconfig/partsynth.pc",
              "share/partsynth/web/index.html",
              "share/partsynth/node_modules/three/build/three.module.js",
              "share/partsynth/node_modules/three/examples/jsm/controls/OrbitControls.js",
              f"{SITE}/partsynth/__init__.py", f"{SITE}/partsynth/__init__.pyi",
              f"{SITE}/partsynth/dask_pipeline.py", "bin/partsynth-dask"]:
        assert (prefix / f).exists(), f


def test_installed_executable(prefix, tmp_path):
    exe = prefix / "bin" / "partsynth"
    assert run(exe, "--version").stdout.strip() == "partsynth 0.1.0"
    run(exe, "--quiet", "sample", "--family", "vases", "--count", 3, "-o", tmp_path / "vases")
    run(exe, "--quiet", "import", tmp_path / "vases", "-o", tmp_path / "v.psdb")
    assert '"shapes": 3' in run(exe, "info", tmp_path / "v.psdb", "--json").stdout


def serve(exe, db):
    """Start `serve` on a free port; returns (process, base URL)."""
    p = subprocess.Popen([str(exe), "serve", str(db), "--port", "0"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    assert line.startswith("serving "), (line, p.stderr.read() if p.poll() is not None else "")
    url = line.split()[1]
    return p, url[: url.index("/", len("http://"))]


def stop(p):
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=30)
    return err


def test_installed_serve_uses_the_installed_viewer(prefix, tmp_path):
    exe = prefix / "bin" / "partsynth"
    index = prefix / "share" / "partsynth" / "web" / "index.html"
    index.write_text(index.read_text() + "<!-- installed copy -->\n")
    p, base = serve(exe, tmp_path / "empty.psdb")
    try:
        page = urllib.request.urlopen(base + "/").read().decode()
        three = urllib.request.urlopen(base + "/node_modules/three/build/three.module.js").read()
    finally:
        err = stop(p)
    assert page.endswith("<!-- installed copy -->\n"), "served from PREFIX/share/partsynth/web"
    assert three == (prefix / "share/partsynth/node_modules/three/build/three.module.js").read_bytes()
    assert "missing" not in err


def test_installed_serve_says_when_the_viewer_is_missing(prefix, tmp_path):
    moved = tmp_path / "web-moved"
    web = prefix / "share" / "partsynth" / "web"
    shutil.move(web, moved)
    try:
        p, _ = serve(prefix / "bin" / "partsynth", tmp_path / "empty.psdb")
        err = stop(p)
    finally:
        shutil.move(moved, web)
    assert f"warning: the viewer's file {web / 'index.html'} is missing" in err


def test_cmake_package_from_a_consumer_project(prefix, tmp_path):
    build = tmp_path / "consumer-build"
    run("cmake", "-S", pathlib.Path(__file__).parent / "consumer", "-B", build,
        f"-DCMAKE_PREFIX_PATH={prefix}", "-DCMAKE_BUILD_TYPE=Release")
    run("cmake", "--build", build, "-j2")
    assert run(build / "consumer", tmp_path / "c.psdb").stdout == "tet 4 body\n"


def test_pkg_config_file_builds_the_consumer(prefix, tmp_path):
    env = dict(os.environ, PKG_CONFIG_PATH=str(prefix / "lib" / "pkgconfig"))
    flags = run("pkg-config", "--cflags", "--libs", "partsynth", env=env).stdout.split()
    includes = [os.path.realpath(f[2:]) for f in flags if f.startswith("-I")]
    assert os.path.realpath(prefix / "include") in includes, "the pkg-config file points into P"
    run("g++", "-O0", pathlib.Path(__file__).parent / "consumer" / "main.cpp", "-o",
        tmp_path / "consumer", *flags)
    assert run(tmp_path / "consumer", tmp_path / "c.psdb").stdout == "tet 4 body\n"


def test_python_module_from_the_prefix(prefix, tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(prefix / SITE)
    code = ("import partsynth, numpy as np; print(partsynth.__file__); "
            "s = partsynth.Shape(np.eye(3), np.array([[0, 1, 2]])); print(s.num_faces)")
    out = run("/usr/bin/python3", "-c", code, env=env, cwd=tmp_path).stdout.split()
    assert out[0].startswith(str(prefix / SITE)) and out[1] == "1"


def test_installed_partsynth_dask_finds_the_installed_module(prefix, tmp_path):
    pytest.importorskip("distributed", reason="python3-distributed is not installed")
    exe = prefix / "bin" / "partsynth"
    run(exe, "--quiet", "sample", "--family", "vases", "--count", 3, "-o", tmp_path / "vases")
    run(exe, "--quiet", "import", tmp_path / "vases", "-o", tmp_path / "v.psdb")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = run(prefix / "bin" / "partsynth-dask", "local:1", "analyze", tmp_path / "v.psdb", "--json",
              env=env, cwd=tmp_path).stdout
    report = json.loads(out)
    assert report["dask"]["graphs_computed"] == 3 and report["dask"]["workers"] == 1
