"""lammps_data_to_ic.py: a LAMMPS `atom_style sph` data file (id type rho esph cv x y z ...) as a
SWIFT-layout initial-condition file for `initial_conditions.builder: file`: type 1 in /PartType0
(fluid), type 2 in /PartType1 (fixed boundary particles), with the data file's masses, densities,
internal energies and positions (z dropped in 2D), and its atom ids as ParticleIDs.

usage: python3 lammps_data_to_ic.py DATA_FILE OUT.h5 [--dimension 2]
"""
import argparse

import h5py
import numpy as np


def read_data(path):
    masses, atoms = {}, []
    section = None
    with open(path) as f:
        for line in f:
            text = line.split("#")[0].strip()
            if not text:
                continue
            if text in ("Masses", "Atoms", "Velocities") or text.startswith("Atoms"):
                section = text.split()[0]
                continue
            words = text.split()
            if section == "Masses":
                masses[int(words[0])] = float(words[1])
            elif section == "Atoms":
                atoms.append([float(w) for w in words[:8]])
    return masses, np.array(atoms)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data")
    ap.add_argument("out")
    ap.add_argument("--dimension", type=int, default=2)
    args = ap.parse_args()
    masses, atoms = read_data(args.data)
    ids, types, rho, esph = atoms[:, 0].astype(np.uint64), atoms[:, 1].astype(int), atoms[:, 2], atoms[:, 3]
    pos = atoms[:, 5:8].copy()
    if args.dimension < 3:
        pos[:, args.dimension:] = 0.0
    with h5py.File(args.out, "w") as f:
        f.create_group("Header").attrs["Dimension"] = np.array([args.dimension], dtype=np.int32)
        for group, atom_type, material in (("PartType0", 1, 0), ("PartType1", 2, 1)):
            sel = types == atom_type
            g = f.create_group(group)
            g["Coordinates"] = pos[sel]
            g["Masses"] = np.array([masses[atom_type]] * int(sel.sum()))
            g["Densities"] = rho[sel]
            g["InternalEnergies"] = esph[sel]
            g["MaterialIDs"] = np.full(int(sel.sum()), material, dtype=np.int32)
            g["ParticleIDs"] = ids[sel]
    print(f"{args.out}: {int((types == 1).sum())} fluid and {int((types == 2).sum())} boundary particles")


if __name__ == "__main__":
    main()
