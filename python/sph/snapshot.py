# sph.snapshot: the one reader of the solver's HDF5 snapshots (GADGET/SWIFT layout: /Header, /Units, /PartType0 fluid, /PartType1 boundary) into numpy arrays.
"""Snapshot reader.

read_snapshot(path) returns a Snapshot whose particle arrays are sorted by ParticleIDs;
read_boundary(path) does the same for the boundary (wall) particles in /PartType1;
snapshot_paths(output_dir) lists a run's snapshot_*.h5 files in name (= time) order.
The layout is the one the README's "Snapshot layout" table describes.
"""
import glob
import os
from dataclasses import dataclass, field

import numpy as np


def _text(value):
    """An HDF5 string attribute (bytes, str or 0-d/1-element array) as str."""
    if isinstance(value, np.ndarray):
        value = value.item() if value.size == 1 else value.tolist()
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return str(value)


def _attrs(obj):
    out = {}
    for key, value in obj.attrs.items():
        if isinstance(value, (bytes, str)) or (isinstance(value, np.ndarray) and value.dtype.kind in "SUO"):
            out[key] = _text(value)
        else:
            out[key] = value
    return out


@dataclass
class Snapshot:
    path: str
    time: float
    step: int
    dimension: int
    kernel: str
    scene: str
    header: dict          # every /Header attribute
    units: dict           # unit names Length, Mass, Time (and the cgs factors of /Units, e.g. "Unit length in cgs (U_L)")
    dataset_units: dict   # dataset name (of the group read) -> its "Units" attribute
    ids: np.ndarray
    pos: np.ndarray       # (N, 3)
    vel: np.ndarray       # (N, 3)
    mass: np.ndarray
    rho: np.ndarray
    pressure: np.ndarray
    u: np.ndarray         # specific internal energy
    h: np.ndarray
    material: np.ndarray = field(default=None)

    @property
    def x(self):
        return self.pos[:, 0]

    @property
    def vx(self):
        return self.vel[:, 0]

    def unit(self, dataset, default=""):
        return self.dataset_units.get(dataset, default)


def read_snapshot(path, part_type="PartType0"):
    """Read one snapshot file (layout of the solver's HDF5 writer); arrays sorted by ParticleIDs.
    part_type selects the particle group: "PartType0" (fluid, the default) or "PartType1"
    (boundary/wall particles, see read_boundary)."""
    import h5py

    with h5py.File(path, "r") as f:
        header = _attrs(f["Header"]) if "Header" in f else {}
        units = _attrs(f["Units"]) if "Units" in f else {}
        if part_type not in f:
            raise KeyError(f"{path} has no particle group /{part_type}")
        g = f[part_type]
        ids = np.asarray(g["ParticleIDs"][...], dtype=np.uint64)
        order = np.argsort(ids, kind="stable")
        data, dunits = {}, {}
        for name in g:
            arr = np.asarray(g[name][...])
            data[name] = arr[order] if arr.shape[:1] == ids.shape else arr
            if "Units" in g[name].attrs:
                dunits[name] = _text(g[name].attrs["Units"])

    def vec(name):
        a = np.asarray(data[name], dtype=float)
        return a.reshape(len(ids), -1) if a.ndim == 1 else a

    # SWIFT layout (README, 'Snapshot layout'): Coordinates lie in [0, BoxSize), the solver's frame is
    # Coordinates + CoordinateOffset (exactly SolverCoordinates where the file has them); Dimension
    # is 3 there and SolverDimension the scene's. Older files: Coordinates in the solver's frame.
    if "SolverCoordinates" in data:
        pos = vec("SolverCoordinates")
    else:
        pos = vec("Coordinates")
        offset = np.asarray(header.get("CoordinateOffset", np.zeros(3)), dtype=float).ravel()
        if np.any(offset != 0.0):
            pos = pos + offset[:pos.shape[1]]
    dim_key = "SolverDimension" if "SolverDimension" in header else "Dimension"
    if "LengthUnit" in header:
        units = {"Length": _text(header["LengthUnit"]), "Mass": _text(header["MassUnit"]),
                 "Time": _text(header["TimeUnit"]), **units}

    return Snapshot(
        path=str(path),
        time=float(np.asarray(header.get("Time", 0.0)).ravel()[0]),
        step=int(np.asarray(header.get("Step", 0)).ravel()[0]),
        dimension=int(np.asarray(header.get(dim_key, 1)).ravel()[0]),
        kernel=_text(header.get("Kernel", "")),
        scene=_text(header.get("Scene", "")),
        header=header, units=units, dataset_units=dunits,
        ids=ids[order], pos=pos, vel=vec("Velocities"),
        mass=np.asarray(data["Masses"], dtype=float), rho=np.asarray(data["Densities"], dtype=float),
        pressure=np.asarray(data["Pressures"], dtype=float),
        # written only when the run evolves or reads e (not for barotropic fluids): zeros then
        u=np.asarray(data["InternalEnergies"], dtype=float) if "InternalEnergies" in data else np.zeros(len(ids)),
        h=np.asarray(data["SmoothingLengths"], dtype=float),
        material=np.asarray(data["MaterialIDs"]) if "MaterialIDs" in data else None,
    )


def read_boundary(path):
    """The boundary (wall) particles, /PartType1, of a snapshot as a Snapshot (same fields)."""
    return read_snapshot(path, part_type="PartType1")


def snapshot_paths(output_dir):
    """The snapshot_*.h5 files of a run's output folder, sorted by name (the solver numbers them in time order)."""
    return sorted(glob.glob(os.path.join(output_dir, "snapshot_*.h5")))
