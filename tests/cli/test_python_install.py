#!/usr/bin/env python3
"""`pip install --no-build-isolation ./python` works offline and gives an importable `dpmapp` package.

A throwaway venv under $TMPDIR, without pip of its own: a .pth file puts the project's venv on its path, so it
sees that venv's pip, setuptools, wheel, numpy and h5py but installs into itself. pip runs with --no-index
(no network) and --no-cache-dir (nothing left in ~/.cache), from a copy of python/ (setuptools builds in
the source folder: the build/ and egg-info it leaves go with the copy). Then, from outside the source tree,
the venv's Python imports the installed package: its files, version and the ParaView script are there.

Usage: test_python_install.py <source dir>   (run with the project's .venv python)
"""
import os
import pathlib
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import unittest

ROOT = pathlib.Path(sys.argv[1]).resolve()

CHECK_INSTALLED = """
import importlib.metadata, pathlib, sys
import dpmapp
package = pathlib.Path(dpmapp.__file__).parent
assert package.is_relative_to(sys.prefix), f"imported {package}, not the installed copy under {sys.prefix}"
assert importlib.metadata.version("dpmapp") == dpmapp.__version__, importlib.metadata.version("dpmapp")
assert (package / "paraview_show.py").is_file(), "the ParaView script is installed with the package"
try:
    dpmapp.open_run(package)
except dpmapp.NotARunFolderError as e:
    print("refused:", e)
else:
    raise AssertionError("a folder without run.yaml was taken for a run folder")
print("installed:", package)
"""


class PipInstall(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="dpm_pyinstall_"))
        if os.environ.get("DPM_KEEP_TEST_FILES") == "1":
            print(f"DPM_KEEP_TEST_FILES: kept {self.tmp}", file=sys.stderr)
        else:
            self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def run_checked(self, *command, cwd=None):
        result = subprocess.run([str(c) for c in command], capture_output=True, text=True, cwd=cwd, timeout=120)
        self.assertEqual(result.returncode, 0, f"{' '.join(map(str, command))}:\n{result.stdout}\n{result.stderr}")
        return result

    def test_offline_install_into_a_fresh_venv(self):
        source = self.tmp / "source"
        shutil.copytree(ROOT / "python", source, ignore=shutil.ignore_patterns("__pycache__", "build", "*.egg-info"))
        venv = self.tmp / "venv"
        self.run_checked(sys.executable, "-m", "venv", "--without-pip", venv)
        python = venv / "bin" / "python"
        site = self.run_checked(python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])")
        shared = sysconfig.get_paths()["purelib"]  # the project's venv, which runs this test
        (pathlib.Path(site.stdout.strip()) / "project_venv.pth").write_text(shared + "\n")

        self.run_checked(python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir",
                         "--quiet", source)
        result = self.run_checked(python, "-c", CHECK_INSTALLED, cwd=self.tmp)
        self.assertIn(f"installed: {venv}", result.stdout)
        self.assertIn("has no run.yaml", result.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
