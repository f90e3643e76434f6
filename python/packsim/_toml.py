"""Python values as the TOML text of a ``--set KEY=VALUE`` override."""

from __future__ import annotations

import json
import math
import numbers
from typing import Any


def toml_value(v: Any) -> str:
    """The TOML spelling of v: bools, integers, floats (shortest exact repr; inf, nan), strings
    (quoted, escaped) and lists of these. A str is always a string (``"box"``), never parsed."""
    if isinstance(v, bool) or type(v).__name__ == "bool_":
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        text = repr(x)
        return text if any(c in text for c in ".en") else text + ".0"
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)  # a JSON string is a TOML basic string
    if isinstance(v, (list, tuple)) or type(v).__name__ == "ndarray":
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} {v!r} as a TOML value")
