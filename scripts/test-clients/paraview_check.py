"""Opens each run's NAME.xmf in one ParaView reader and compares what reaches the pipeline with
the HDF5 datasets read by h5py: the points, the time steps and every attribute at every step.
Usage: pvbatch paraview_check.py xdmf|xdmf3 RUN.xmf...  (exit status 1 on any difference)"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager
from paraview.simple import Delete, XDMFReader, Xdmf3ReaderS
from vtk.util.numpy_support import vtk_to_numpy

FIELDS = ("damage", "displacement", "velocity", "energy_density")


def expected(h5, k, name):
    """The values a viewer should show: the run's own dataset, or its double copy for wider runs."""
    group = h5[f"/snapshots/{k}"]
    values = group[name + "_f64"][()] if name + "_f64" in group else group[name][()]
    if values.ndim == 3:  # (ny, nx, 2) -> (nodes, 3) with z = 0
        values = np.concatenate([values.reshape(-1, 2), np.zeros((values.shape[0] * values.shape[1], 1), values.dtype)], 1)
    return values.reshape(values.shape[0], -1) if values.ndim == 2 and values.shape[1] == 3 else values.reshape(-1)


def check(reader_name, xmf):
    # An absolute path: the XDMF3 reader joins a bare file name and the .h5 name into one path.
    xmf = os.path.abspath(xmf)
    reader = XDMFReader(FileNames=[xmf]) if reader_name == "xdmf" else Xdmf3ReaderS(FileName=[xmf])
    problems = []
    with h5py.File(xmf[: -len(".xmf")] + ".h5", "r") as h5:
        snapshots = sorted(h5["/snapshots"], key=int)
        times = [float(h5[f"/snapshots/{k}/time"][0]) for k in snapshots]
        if list(reader.TimestepValues) != times:
            problems.append(f"time steps {list(reader.TimestepValues)} != {times}")
        points = np.stack([h5["/grid/x"][()].reshape(-1), h5["/grid/y"][()].reshape(-1), np.zeros(h5["/grid/x"].size)], 1)
        for k, t in zip(snapshots, times):
            reader.UpdatePipeline(t)
            data = servermanager.Fetch(reader)
            if not np.array_equal(vtk_to_numpy(data.GetPoints().GetData()), points):
                problems.append(f"t={t}: points differ from /grid/x, /grid/y")
            for name in FIELDS:
                array = data.GetPointData().GetArray(name)
                if array is None:
                    problems.append(f"t={t}: {name} did not load")
                    continue
                got, want = vtk_to_numpy(array), expected(h5, k, name)
                if got.dtype != want.dtype or not np.array_equal(got, want):
                    problems.append(f"t={t}: {name} {got.dtype}{got.shape} != {want.dtype}{want.shape} "
                                    f"(largest difference {np.abs(got.astype(float) - want).max() if got.shape == want.shape else 'n/a'})")
            print(f"  {reader_name:5} {os.path.basename(os.path.dirname(xmf))}: t={t:.3e}: "
                  f"{data.GetClassName()} {data.GetNumberOfPoints()} points, {', '.join(FIELDS)} compared", flush=True)
    Delete(reader)
    return problems


def main():
    reader_name, runs = sys.argv[1], sys.argv[2:]
    failed = False
    for xmf in runs:
        for p in check(reader_name, xmf):
            print(f"FAIL {reader_name} {xmf}: {p}", flush=True)
            failed = True
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
