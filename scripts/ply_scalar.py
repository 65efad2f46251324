"""Read one per-vertex scalar property and the vertex positions from a PLY file (ASCII or binary
little endian), as numpy arrays. Used by the MeshLab comparison (tests/cli/meshlab_apss.sh)."""
import sys
import numpy as np

TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
         "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
         "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read(path, name):
    with open(path, "rb") as f:
        fmt, props, nvert = None, [], 0
        element = None
        while True:
            line = f.readline().decode("ascii", "replace").strip()
            if line.startswith("format"):
                fmt = line.split()[1]
            elif line.startswith("element"):
                element = line.split()[1]
                if element == "vertex":
                    nvert = int(line.split()[2])
            elif line.startswith("property") and element == "vertex":
                parts = line.split()
                if parts[1] == "list":
                    raise ValueError(f"{path}: list property in vertex element")
                props.append((parts[2], TYPES[parts[1]]))
            elif line == "end_header":
                break
        names = [p[0] for p in props]
        if name not in names:
            raise ValueError(f"{path}: no vertex property '{name}' (has {', '.join(names)})")
        if fmt == "ascii":
            data = np.loadtxt(f, max_rows=nvert, usecols=range(len(props)), ndmin=2)
            return data[:, :3], data[:, names.index(name)]
        if fmt != "binary_little_endian":
            raise ValueError(f"{path}: unsupported PLY format {fmt}")
        dtype = np.dtype([(n, "<" + t) for n, t in props])
        v = np.frombuffer(f.read(dtype.itemsize * nvert), dtype=dtype, count=nvert)
        return np.stack([v["x"], v["y"], v["z"]], axis=1).astype(float), v[name].astype(float)


if __name__ == "__main__":
    xyz, s = read(sys.argv[1], sys.argv[2])
    print(len(s), np.nanmedian(s))
