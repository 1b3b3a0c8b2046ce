"""Scenarios from Python data: a dict (or list, numbers, strings) written as
YAML text that the scenario reader reads like a file.

The text is block-style YAML with one key per line, so that an error message
``<dict>:12:5: ...`` points at a line of ``to_yaml(d)`` (also kept as
``Simulation.scenario_text``)."""

import json
import math
import numbers

__all__ = ["to_yaml"]


def _scalar(v, where):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return ".nan"
        if math.isinf(x):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)
    if isinstance(v, str):
        # A JSON string is a valid double-quoted YAML scalar.
        return json.dumps(v)
    if hasattr(v, "__fspath__"):
        return json.dumps(str(v.__fspath__()))
    raise TypeError(f"scenario: {where}: cannot write a {type(v).__name__} as YAML "
                    "(use dicts, lists, numbers, strings, booleans)")


def _is_scalar(v):
    return not isinstance(v, (dict, list, tuple)) and not hasattr(v, "tolist")


def _plain(v):
    # NumPy arrays and scalars: their Python values.
    return v.tolist() if hasattr(v, "tolist") else v


def _emit(v, indent, where, out):
    v = _plain(v)
    pad = "  " * indent
    if isinstance(v, dict):
        if not v:
            out.append(pad + "{}")
        for k, item in v.items():
            if not isinstance(k, str):
                raise TypeError(f"scenario: {where}: keys must be strings, got {k!r}")
            item = _plain(item)
            key = json.dumps(k) if not k.replace("_", "").replace("-", "").isalnum() else k
            path = f"{where}.{k}" if where else k
            if _is_scalar(item):
                out.append(f"{pad}{key}: {_scalar(item, path)}")
            elif isinstance(item, (list, tuple)) and all(_is_scalar(_plain(x)) for x in item):
                # Short vectors stay on their line: position: [0, 0, 1]
                out.append(f"{pad}{key}: [" +
                           ", ".join(_scalar(_plain(x), path) for x in item) + "]")
            elif isinstance(item, dict) and not item:
                out.append(f"{pad}{key}: {{}}")
            else:
                out.append(f"{pad}{key}:")
                _emit(item, indent + 1, path, out)
    elif isinstance(v, (list, tuple)):
        if not v:
            out.append(pad + "[]")
        for i, item in enumerate(v):
            item = _plain(item)
            path = f"{where}[{i}]"
            if _is_scalar(item):
                out.append(f"{pad}- {_scalar(item, path)}")
            else:
                sub = []
                _emit(item, indent + 1, path, sub)
                # The first line of the item goes after the dash.
                sub[0] = pad + "- " + sub[0].lstrip()
                out.extend(sub)
    else:
        out.append(pad + _scalar(v, where))


def to_yaml(scenario):
    """The YAML text of a scenario given as a dict."""
    if not isinstance(scenario, dict):
        raise TypeError(f"scenario: expected a dict, got {type(scenario).__name__}")
    out = []
    _emit(scenario, 0, "", out)
    return "\n".join(out) + "\n"
