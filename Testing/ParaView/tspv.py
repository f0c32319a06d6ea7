"""Shared helpers of the TensorScope ParaView (pvbatch / pvpython) tests.

The tests run with the environment of Testing/CMakeLists.txt:
TENSORSCOPE_PLUGIN (the built TensorScope.so), PYTHONPATH (the build's
`tensorscope` package), TENSORSCOPE_DATA and TENSORSCOPE_TEMP.
"""
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import LoadPlugin
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow

SKIP = 125


def require_env(name):
    value = os.environ.get(name)
    if not value:
        print("environment variable %s is not set; run through ctest" % name)
        sys.exit(1)
    return value


def load_plugin(ns):
    """Load the TensorScope plugin into the namespace @p ns (the caller's globals())."""
    path = require_env("TENSORSCOPE_PLUGIN")
    if not os.path.exists(path):
        print("plugin not found: %s" % path)
        sys.exit(1)
    LoadPlugin(path, remote=False, ns=ns)
    return path


class Checker:
    """Collects failed checks so that one run reports all of them."""

    def __init__(self, name):
        self.name = name
        self.failures = []
        self.count = 0

    def check(self, condition, message):
        self.count += 1
        if not condition:
            self.failures.append(message)
            print("FAIL: " + message)
        return bool(condition)

    def finish(self):
        if self.failures:
            print("%s: %d of %d checks failed" % (self.name, len(self.failures), self.count))
            sys.exit(1)
        print("%s: all %d checks passed" % (self.name, self.count))
        sys.exit(0)


class ErrorCapture:
    """Records VTK error messages: those of the given VTK objects (their
    ErrorEvent, which vtkErrorMacro invokes instead of printing) and those
    that reach the output window (e.g. the executive's "returned failure")."""

    def __init__(self, *objects):
        self.messages = []
        self._observed = []

        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            self.messages.append(str(text))

        self._callback = on_error
        window = vtkOutputWindow.GetInstance()
        self._observed.append((window, window.AddObserver(vtkCommand.ErrorEvent, on_error)))
        for obj in objects:
            self._observed.append((obj, obj.AddObserver(vtkCommand.ErrorEvent, on_error)))

    def text(self):
        return "\n".join(self.messages)

    def clear(self):
        self.messages = []

    def close(self):
        for obj, tag in self._observed:
            obj.RemoveObserver(tag)
        self._observed = []


def point_array(dataset, name):
    a = dataset.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a).astype(np.float64)


def cell_array(dataset, name):
    a = dataset.GetCellData().GetArray(name)
    return None if a is None else vtk_to_numpy(a).astype(np.float64)


def array_names(attributes):
    return [attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays())]


def relative_difference(a, b):
    """max |a - b| / max(max |b|, tiny): the tests' relative error measure."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    scale = max(float(np.max(np.abs(b))) if b.size else 0.0, 1e-300)
    return float(np.max(np.abs(a - b))) / scale if a.size else 0.0


def fetch(proxy):
    """The proxy's output on this (client) process, via servermanager.Fetch."""
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy)


def check_defaults(checker, proxy, name, vtk_object, skip=()):
    """XML default_values of @p proxy == what the C++ constructor of
    @p vtk_object sets (every property but Input and @p skip)."""
    import builtins
    for pname in proxy.ListProperties():
        if pname in ("Input",) or pname in skip:
            continue
        sm = proxy.GetProperty(pname).SMProperty
        command = sm.GetCommand()
        getter = getattr(vtk_object, "Get" + command[3:], None)
        if getter is None:
            checker.check(False, "%s.%s: VTK object has no Get%s" % (name, pname, command[3:]))
            continue
        expected = getter()
        expected = list(expected) if isinstance(expected, (tuple, list)) else [expected]
        got = [sm.GetElement(i) for i in range(sm.GetNumberOfElements())]
        if isinstance(expected[0], float):
            same = len(got) == len(expected) and builtins.all(
                builtins.abs(a - b) <= 1e-15 * builtins.max(1.0, builtins.abs(b)) for a, b in zip(got, expected))
        elif isinstance(expected[0], bool):
            same = got == [int(e) for e in expected]
        else:
            same = got == expected
        checker.check(same, "%s.%s: XML default %r != C++ default %r" % (name, pname, got, expected))

