"""Exit 0 when every case under both folders has the same angles, to the last bit, in result.json."""
import json
import pathlib
import sys

KEYS = ("alpha_x_deg", "alpha_z_deg", "alpha_deg", "alpha_fit_deg", "steps", "spheres")


def angles(root):
    out = {}
    for path in sorted(pathlib.Path(root).glob("*/result.json")):
        result = json.loads(path.read_text())
        out[path.parent.name] = tuple(repr(result.get(k)) for k in KEYS)
    return out


a, b = angles(sys.argv[1]), angles(sys.argv[2])
if not a or a != b:
    for name in sorted(set(a) | set(b)):
        if a.get(name) != b.get(name):
            print(f"{name}: {a.get(name)} != {b.get(name)}")
    sys.exit(1)
print(f"same angles in {len(a)} cases")
