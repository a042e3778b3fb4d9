"""How the binding hands out the C structs' array fields: numpy views that share the struct's
memory (writing to them writes the struct), or plain lists (copies) without numpy.

numpy is a dependency of the package; ``REACT_C_NO_NUMPY=1`` in the environment (or numpy not
importable) switches to lists, for the rare user who cannot have it.
"""
from __future__ import annotations

import ctypes
import os
from typing import Any

if os.environ.get("REACT_C_NO_NUMPY", "") not in ("", "0"):
    np = None
else:
    try:
        import numpy as np
    except ImportError:  # pragma: no cover - exercised with REACT_C_NO_NUMPY
        np = None

#: True when arrays are numpy views (False: plain lists).
HAVE_NUMPY: bool = np is not None


def plain(value: Any) -> Any:
    """Lists for arrays (ctypes or numpy), dicts for structs, the value itself otherwise."""
    if isinstance(value, ctypes.Array):
        return [plain(v) for v in value]
    if np is not None and isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, ctypes.Structure):
        return {name: plain(getattr(value, name)) for name, *_ in value._fields_}
    return value


def view(arr: Any) -> Any:
    """A numpy view of a ctypes array (shares memory), or a plain list copy without numpy."""
    if np is not None:
        return np.ctypeslib.as_array(arr)
    return plain(arr)


def assign(dst: ctypes.Array, values: Any) -> None:
    """Writes values (nested sequences or an ndarray of dst's shape) into a ctypes array."""
    if isinstance(values, type(dst)):
        ctypes.memmove(ctypes.addressof(dst), ctypes.addressof(values), ctypes.sizeof(dst))
        return
    if np is not None:
        target = np.ctypeslib.as_array(dst)
        src = np.asarray(values)
        if src.shape != target.shape:
            raise ValueError(f"expected shape {target.shape}, got {src.shape}")
        target[...] = src
        return
    values = list(values.tolist() if hasattr(values, "tolist") else values)
    if len(values) != len(dst):
        raise ValueError(f"expected {len(dst)} values, got {len(values)}")
    if len(dst) and isinstance(dst[0], ctypes.Array):
        for d, v in zip(dst, values):
            assign(d, v)
    else:
        for i, v in enumerate(values):
            dst[i] = v
