"""sph.sod_table: print the table of L1 errors of Sod runs from the errors.yaml each run writes.

usage: python3 -m sph.sod_table OUTPUT_DIR [OUTPUT_DIR ...]
"""
import os
import sys

from sph.run_summary import read_errors


def main(dirs):
    rows = []
    for d in dirs:
        e = read_errors(os.path.join(d, "errors.yaml"))
        rows.append(e)
    header = ("| scene | kernel | particles | steps | ranks | wall [s] | L1 density [kg/m] | L1 velocity [m/s] "
              "| L1 pressure [N] | L1 energy [J/kg] |")
    print(header)
    print("|---|---|---|---|---|---|---|---|---|---|")
    for e in rows:
        print("| {} | {} | {} | {} | {} | {:.3f} | {:.5f} | {:.5f} | {:.5f} | {:.5f} |".format(
            e["scene"], e["kernel"], e["particles"], e["steps"], e["ranks"], float(e["wall_time_s"]),
            float(e["l1.density"]), float(e["l1.velocity"]), float(e["l1.pressure"]),
            float(e["l1.internal_energy"])))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
