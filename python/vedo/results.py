"""Result files (HDF5, written by vedo-sim or Simulation.run) as NumPy
arrays with names and units, on top of h5py. Layout: host/src/output/ResultWriter.cpp.

    with vedo.Results("run.h5") as r:
        r.series["time"], r.series.units["kinetic_translational"]   # [T]
        r.frames["position"]                                         # [T, N, 3]
        r.frame(-1)["velocity"]                                      # [N, 3]
        r.measurements["outflow"]["mass_rate"], .summary, .type
        r.contacts(-1)["force"]                                      # [M, 3]

Every array is read from the file when asked for (a copy in memory); rows
of per-body arrays are bodies in id order (r.ids)."""

import h5py
import numpy as np

__all__ = ["Results", "Table"]


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


class Table(dict):
    """Named arrays (name -> ndarray) with `units` (name -> unit, "-" for
    none) and `attrs` (other attributes of the group, e.g. a measurement's
    summary)."""

    def __init__(self, arrays=(), units=None, attrs=None):
        super().__init__(arrays)
        self.units = dict(units or {})
        self.attrs = dict(attrs or {})

    @property
    def names(self):
        return list(self.keys())

    def __repr__(self):
        cols = ", ".join(f"{k} [{self.units.get(k, '-')}] {v.shape}" for k, v in self.items())
        return f"Table({cols})"


def _table(group, names=None, select=()):
    arrays, units = {}, {}
    for name in names if names is not None else group.keys():
        d = group[name]
        if not isinstance(d, h5py.Dataset):
            continue
        arrays[name] = d[select] if select != () else d[()]
        units[name] = _text(d.attrs.get("unit", "-"))
    return arrays, units


class Results:
    """An open result file. Use as a context manager or call close()."""

    def __init__(self, path):
        self.path = path
        try:
            self._f = h5py.File(path, "r")
        except OSError as e:
            raise OSError(f"{path}: not a readable HDF5 result file ({e})") from None
        fmt = _text(self._f["meta"].attrs.get("format", "")) if "meta" in self._f else ""
        if fmt != "vedo-results":
            self._f.close()
            raise ValueError(f"{path}: not a vedo result file (no /meta format 'vedo-results')")

    def close(self):
        self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # Run description
    @property
    def meta(self):
        """/meta attributes: format, code_version, scenario, plugins, dt, ..."""
        return {k: (_text(v) if isinstance(v, (bytes, str)) else v)
                for k, v in self._f["meta"].attrs.items()}

    @property
    def scenario(self):
        """The scenario text the run was made from."""
        return _text(self._f["meta"].attrs["scenario"])

    # Bodies
    @property
    def ids(self):
        return self._f["static/id"][()]

    @property
    def static(self):
        """Per body in id order: id, model, group, shape, radius, diameter, mass."""
        st = self._f["static"]
        names = [k for k in st.keys()
                 if isinstance(st[k], h5py.Dataset) and not k.endswith("_names")]
        return Table(*_table(st, names))

    def names(self, kind):
        """The name table of 'model', 'group' or 'shape' (index -> name)."""
        return [_text(s) for s in self._f[f"static/{kind}_names"][()]]

    # Time series
    @property
    def series(self):
        """[T] per output step: step, time, energies, contacts, pairs, removed."""
        return Table(*_table(self._f["series"]))

    @property
    def times(self):
        return self._f["series/time"][()]

    def __len__(self):
        return self._f["series/time"].shape[0]

    @property
    def frames(self):
        """[T, N, 3] position, velocity, angular_velocity; [T, N, 4] orientation (w, x, y, z)."""
        return Table(*_table(self._f["frames"]))

    def frame(self, k):
        """Frame k (negative counts from the end): [N, ...] arrays; attrs time and step."""
        k = self._frame_index(k)
        t = Table(*_table(self._f["frames"], select=k))
        t.attrs = {"time": float(self._f["series/time"][k]),
                   "step": int(self._f["series/step"][k])}
        return t

    def _frame_index(self, k):
        n = len(self)
        if not -n <= k < n:
            raise IndexError(f"{self.path}: frame {k} out of range ({n} frames)")
        return k % n

    # Measurements
    @property
    def measurements(self):
        """name -> Table of its columns (time first) with attrs type and the summary values."""
        out = {}
        if "measurements" not in self._f:
            return out
        for name, g in self._f["measurements"].items():
            arrays, units = _table(g)
            attrs = {k: (_text(v) if isinstance(v, (bytes, str)) else v)
                     for k, v in g.attrs.items()}
            out[name] = Table(arrays, units, attrs)
        return out

    # Contacts
    @property
    def has_contacts(self):
        return "contacts" in self._f

    def contact_counts(self):
        """[T] contacts stored at each frame."""
        self._need_contacts()
        return self._f["contacts/count"][()]

    def contacts(self, k):
        """The contacts of frame k: body_ids, rows [M, 2], group [M], point,
        normal, force (on the first body) [M, 3], overlap [M]."""
        self._need_contacts()
        k = self._frame_index(k)
        c = self._f["contacts"]
        lo = int(c["offset"][k])
        hi = lo + int(c["count"][k])
        names = [n for n in c.keys() if n not in ("offset", "count")]
        t = Table(*_table(c, names, select=np.s_[lo:hi]))
        t.attrs = {"time": float(self._f["series/time"][k]), "frame": k}
        return t

    def _need_contacts(self):
        if not self.has_contacts:
            raise KeyError(f"{self.path}: no /contacts (run with output: {{contacts: true}})")

    def __repr__(self):
        return f"<vedo.Results {self.path!r}: {len(self)} frames, {len(self.ids)} bodies>"
