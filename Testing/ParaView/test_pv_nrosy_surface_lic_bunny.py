"""The 4-RoSy on the bunny of test_pv_nrosy_surface_lic.py (real data; skips
with exit code 125 when TENSORSCOPE_DATA has no meshes/bunny.off)."""
import os
import sys

sys.argv = [os.path.join(os.path.dirname(os.path.abspath(__file__)), "test_pv_nrosy_surface_lic.py"), "bunny"]
sys.path.insert(0, os.path.dirname(sys.argv[0]))
with open(sys.argv[0]) as f:
    exec(compile(f.read(), sys.argv[0], "exec"))
