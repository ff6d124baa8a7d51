"""The PEP 517 build backend of `pip install .` (pyproject.toml): CMake builds
the Python package and, with WHIP_PIP_CLI (default ON), the `whip` CLI; the
CMake component `pip` (apps/python/CMakeLists.txt) is the wheel's tree.

Offline and with nothing but the standard library, CMake, a C++17 compiler and
the Debian packages the build needs (pybind11-dev, python3-dev, the engine's
libraries): `pip install --no-build-isolation .`. Settings, by pip's
`--config-settings NAME=VALUE` (pip 23.0 has no -C) or the environment:
  WHIP_PIP_CLI        ON (default) or OFF: the console command `whip`
  WHIP_PIP_BUILD_DIR  the CMake build folder (default build-pip/ in the source tree; reused)
  WHIP_JOBS           parallel build jobs (default: all cores)
  WHIP_CMAKE_ARGS     extra configure arguments
ccache is the compiler launcher when it is installed.
"""
import base64
import hashlib
import os
import re
import shlex
import shutil
import stat
import subprocess
import sys
import sysconfig
import tarfile
import tempfile
import zipfile
from pathlib import Path

try:
    import tomllib
except ImportError:  # Python < 3.11: the metadata below then needs no TOML parser
    tomllib = None

ROOT = Path(__file__).resolve().parents[2]
NAME = "whip"


def _setting(config_settings, name, default):
    value = (config_settings or {}).get(name)
    if value is None:
        value = os.environ.get(name, default)
    return str(value)


def _cli(config_settings):
    value = _setting(config_settings, "WHIP_PIP_CLI", "ON").upper()
    if value not in ("ON", "OFF", "1", "0", "TRUE", "FALSE", "YES", "NO"):
        raise ValueError(f"WHIP_PIP_CLI={value}: expected ON or OFF")
    return value in ("ON", "1", "TRUE", "YES")


def _version():
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(whip\s+VERSION\s+([0-9.]+)", text)
    if not match:
        raise RuntimeError("CMakeLists.txt: no project(whip VERSION x.y.z)")
    return match.group(1)


def _project():
    if tomllib is None:
        return {"description": "", "requires-python": ">=3.7", "dependencies": ["numpy"],
                "license": {"text": "BSD-3-Clause"}}
    with open(ROOT / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]


def _dist_info():
    return f"{NAME}-{_version()}.dist-info"


def _tag():
    impl = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{impl}-{impl}-{platform}"


def _metadata_files(cli):
    project = _project()
    lines = ["Metadata-Version: 2.1", f"Name: {NAME}", f"Version: {_version()}",
             f"Summary: {project.get('description', '')}",
             f"License: {project.get('license', {}).get('text', 'BSD-3-Clause')}",
             f"Requires-Python: {project.get('requires-python', '>=3.7')}"]
    lines += [f"Requires-Dist: {d}" for d in project.get("dependencies", [])]
    files = {"METADATA": "\n".join(lines) + "\n",
             "WHEEL": f"Wheel-Version: 1.0\nGenerator: whip pip_backend\nRoot-Is-Purelib: false\nTag: {_tag()}\n"}
    if cli:
        scripts = project.get("scripts", {"whip": "whip._cli:main"})
        files["entry_points.txt"] = "[console_scripts]\n" + "".join(f"{k} = {v}\n" for k, v in scripts.items())
    return files


def get_requires_for_build_wheel(config_settings=None):
    return []  # CMake, the compiler and pybind11 are the system's (Debian packages)


def get_requires_for_build_sdist(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    info = Path(metadata_directory) / _dist_info()
    info.mkdir(parents=True, exist_ok=True)
    for name, text in _metadata_files(_cli(config_settings)).items():
        (info / name).write_text(text)
    return info.name


def _run(args, log):
    print("whip pip_backend:", " ".join(shlex.quote(str(a)) for a in args), file=log, flush=True)
    subprocess.run([str(a) for a in args], check=True, stdout=log, stderr=subprocess.STDOUT)


def _build(config_settings, stage):
    """Configures and builds with CMake, then installs the component pip into `stage`."""
    cmake = shutil.which("cmake")
    if cmake is None:
        raise RuntimeError("pip install whip needs CMake >= 3.25 (Debian cmake) on PATH")
    build = Path(_setting(config_settings, "WHIP_PIP_BUILD_DIR", str(ROOT / "build-pip")))
    jobs = _setting(config_settings, "WHIP_JOBS", str(os.cpu_count() or 1))
    cli = _cli(config_settings)
    configure = [cmake, "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DWHIP_BUILD_TESTS=OFF",
                 "-DWHIP_BUILD_BENCH=OFF", "-DWHIP_BUILD_PYTHON=ON", f"-DWHIP_PIP_CLI={'ON' if cli else 'OFF'}",
                 f"-DPython_EXECUTABLE={sys.executable}"]
    if shutil.which("ccache"):  # as scripts/compiler-cache.sh: paths relative to the clone, so build/'s objects serve
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        os.environ.setdefault("CCACHE_BASEDIR", str(ROOT))
    configure += shlex.split(_setting(config_settings, "WHIP_CMAKE_ARGS", ""))
    targets = ["whip_python"] + (["whip"] if cli else [])
    log = sys.stderr  # pip shows it with -v, and on failure
    _run(configure, log)
    _run([cmake, "--build", build, "-j", jobs] + [a for t in targets for a in ("--target", t)], log)
    _run([cmake, "--install", build, "--component", "pip", "--prefix", stage], log)
    if cli and not (Path(stage) / "whip" / "cli" / "bin" / "whip").exists():
        raise RuntimeError("the CMake component pip holds no whip/cli/bin/whip")
    return cli


def _record_line(path, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{path},sha256={digest},{len(data)}"


def _zip_info(arcname, executable):
    """A regular file's entry (pip keeps the executable bit only with S_IFREG set)."""
    info = zipfile.ZipInfo(arcname, date_time=(2020, 1, 1, 0, 0, 0))
    info.external_attr = (stat.S_IFREG | (0o755 if executable else 0o644)) << 16
    info.compress_type = zipfile.ZIP_DEFLATED
    return info


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    with tempfile.TemporaryDirectory(prefix="whip-wheel-") as stage:
        cli = _build(config_settings, stage)
        wheel = Path(wheel_directory) / f"{NAME}-{_version()}-{_tag()}.whl"
        record = []
        with zipfile.ZipFile(wheel, "w", zipfile.ZIP_DEFLATED) as z:
            for path in sorted(Path(stage).rglob("*")):
                if path.is_dir():
                    continue
                arcname = path.relative_to(stage).as_posix()
                data = path.read_bytes()
                z.writestr(_zip_info(arcname, os.access(path, os.X_OK)), data)
                record.append(_record_line(arcname, data))
            info_dir = _dist_info()
            for name, text in _metadata_files(cli).items():
                data = text.encode()
                z.writestr(_zip_info(f"{info_dir}/{name}", False), data)
                record.append(_record_line(f"{info_dir}/{name}", data))
            record.append(f"{info_dir}/RECORD,,")
            z.writestr(_zip_info(f"{info_dir}/RECORD", False), "\n".join(record) + "\n")
    return wheel.name


def build_sdist(sdist_directory, config_settings=None):
    """The tracked files (git ls-files) as NAME-VERSION.tar.gz."""
    base = f"{NAME}-{_version()}"
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], check=True, capture_output=True).stdout
    sdist = Path(sdist_directory) / f"{base}.tar.gz"
    with tarfile.open(sdist, "w:gz") as tar:
        for name in files.decode().split("\0"):
            if name and (ROOT / name).is_file():
                tar.add(ROOT / name, arcname=f"{base}/{name}")
    return sdist.name
