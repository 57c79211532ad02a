"""One private temporary directory per script, removed when the script exits.

fmpy's `extract` unpacks each FMU into a new temporary directory that it never removes, and ecos
unpacks the SSP into one (`ecos_ssp_*`) that it keeps too. Both take the system's temporary
directory from TMPDIR, so pointing it (and Python's `tempfile`) at a directory of our own, removed at
exit, collects whatever they leave behind.
"""
import atexit
import os
import shutil
import tempfile

_root = tempfile.mkdtemp(prefix="ecowalker-fmu-")
atexit.register(shutil.rmtree, _root, ignore_errors=True)
os.environ["TMPDIR"] = _root
tempfile.tempdir = _root
