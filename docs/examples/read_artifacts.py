"""Reads a run's artifacts with h5py (Debian: apt-get install python3-h5py, then run it with
/usr/bin/python3; a Python of its own on PATH, such as pyenv's or conda's, needs its own
h5py): per packing the grains and the contacts per grain Z, per profile its samples, the
overloads used, and the shear maximum max |h sigma_xz / F0| with the standard error over
samples at that point, then the provenance every artifact carries. Dataset and attribute
names: docs/artifacts.md.

usage: /usr/bin/python3 docs/examples/read_artifacts.py runs/W
"""
import sys
from pathlib import Path

import h5py
import numpy as np

def text(value):
    """A string attribute (HDF5 fixed-length strings come back as bytes)."""
    return value.decode() if isinstance(value, bytes) else str(value)


run = Path(sys.argv[1])
for packing in sorted(run.glob("*/s*/packing.h5")):
    with h5py.File(packing, "r") as f:
        fixed = f["engine/fixed"][:]
        print(f"{packing.relative_to(run)}: {int((fixed == 0).sum())} grains, "
              f"Z {float(f['microstructure/z_all'][()]):.4f}")

for path in sorted(run.glob("*/profile-*.h5")):
    with h5py.File(path, "r") as f:
        a = f.attrs
        xz = f["profile/h_sigma_xz"][:]
        se = f["profile/h_se_xz"][:]
        k = int(np.argmax(np.abs(xz)))
        print(f"{path.relative_to(run)}: {text(a['preparation'])}, {float(a['direction_deg']):g} deg, "
              f"{int(a['samples'])} samples, {int(a['overloads'])} overloads used, "
              f"max |h sigma_xz / F0| {abs(xz[k]):.3f} +- {se[k]:.3f} at x/h {f['profile/x_over_h'][k]:.2f}")

first = next(iter(sorted(run.glob("*/profile-*.h5"))), None)
if first is not None:
    with h5py.File(first, "r") as f:
        a = f.attrs
        print(f"provenance of {first.relative_to(run)}: stage {text(a['stage'])}, program {text(a['program_version'])}, "
              f"content_sha256 {text(a['content_sha256'])[:12]}...")
