# sph.run_summary: reads the run summary errors.yaml the solver writes into every output folder (no PyYAML needed).
"""read_errors(path) returns the flat key -> string map of an errors.yaml; the nested l1 map
becomes keys l1.density, l1.velocity, l1.pressure, l1.internal_energy."""


def read_errors(path):
    """Read the flat errors.yaml the solver writes (keys, and the nested l1 map) without PyYAML."""
    values, section = {}, None
    with open(path) as f:
        for line in f:
            text = line.split("#", 1)[0].rstrip()
            if not text.strip():
                continue
            key, _, value = text.strip().partition(":")
            value = value.strip()
            if line.startswith("  ") and section:
                values[section + "." + key] = value
            elif value == "":
                section = key
            else:
                section = None
                values[key] = value
    return values
