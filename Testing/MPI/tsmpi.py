"""Shared helpers of the TensorScope MPI tests: pvbatch on 2 ranks, with the
environment of Testing/CMakeLists.txt (TENSORSCOPE_PLUGIN, PYTHONPATH)."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

failures = []


def check(condition, message):
    """Records (and prints) a failed check; the script goes on."""
    if not condition:
        failures.append(message)
        print("FAIL: " + message)


def start(ns, ranks=2):
    """Loads the TensorScope plugin into @p ns (the script's globals) and
    returns the number of ranks; exits unless it is @p ranks."""
    LoadPlugin(os.environ["TENSORSCOPE_PLUGIN"], remote=False, ns=ns)
    n = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    if n != ranks:
        print("FAIL: expected %d ranks (mpirun -np %d), got %d" % (ranks, ranks, n))
        sys.exit(1)
    return n


def finish(name):
    """Exits with 1 if any check failed."""
    if failures:
        print("%s: %d check(s) failed" % (name, len(failures)))
        sys.exit(1)
    print("%s: OK" % name)
