"""A JSON Schema of the scenario file format, generated from the dataclasses of :mod:`aif_traffic.scenario`.

For editors (TOML language servers such as Taplo or Even Better TOML take a JSON Schema):
``aif-traffic schema --out scenario.schema.json``.  The committed copy is
``docs/scenario.schema.json``; a test keeps it in step with the code.
"""

from __future__ import annotations

import dataclasses
import typing
from typing import Any, Literal

from aif_traffic.scenario import Scenario, optional_inner


def _field_schema(tp, meta: dict) -> dict[str, Any]:
    if optional_inner(tp) is not None:  # a key that may be left unset: its type, and no default
        tp = optional_inner(tp)
    origin = typing.get_origin(tp)
    if origin is Literal:
        out: dict[str, Any] = {"enum": list(typing.get_args(tp))}
    elif dataclasses.is_dataclass(tp):
        out = _object_schema(tp)
    elif origin is list:
        out = {"type": "array", "items": _field_schema(typing.get_args(tp)[0], {})}
    elif origin is tuple:
        n = len(typing.get_args(tp))
        out = {"type": "array", "items": {"type": "number"}, "minItems": n, "maxItems": n}
    elif tp is dict:
        out = {"type": "object"}
    else:
        out = {"type": {float: "number", int: "integer", bool: "boolean", str: "string"}[tp]}
    lo, hi = meta.get("lo"), meta.get("hi")
    if lo is not None:
        out["exclusiveMinimum" if meta.get("lo_open") else "minimum"] = lo
    if hi is not None:
        out["exclusiveMaximum" if meta.get("hi_open") else "maximum"] = hi
    doc = " ".join(x for x in (meta.get("doc", ""), f"[{meta['unit']}]" if meta.get("unit") else "") if x)
    if doc:
        out["description"] = doc
    return out


def _object_schema(cls) -> dict[str, Any]:
    hints = typing.get_type_hints(cls)
    props, required = {}, []
    for f in dataclasses.fields(cls):
        if f.metadata.get("internal"):
            continue
        props[f.name] = _field_schema(hints[f.name], dict(f.metadata))
        if cls.__name__ == "World" and f.name == "occluders":  # a list of boxes, or the one string
            props[f.name] = {"oneOf": [props[f.name], {"const": "from_simulation"}],
                             "description": props[f.name].pop("description", "")}
        if cls.__name__ == "World" and f.name == "pedestrian_sites":  # a list of sites, or the one string
            props[f.name] = {"oneOf": [props[f.name], {"const": "from_crossings"}],
                             "description": props[f.name].pop("description", "")}
        if f.default is not None and f.default is not dataclasses.MISSING:  # (None: unset, no value to show)
            default = f.default
            props[f.name]["default"] = list(default) if isinstance(default, tuple) else default
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            required.append(f.name)
    out: dict[str, Any] = {"type": "object", "properties": props, "additionalProperties": False}
    if required:
        out["required"] = required
    return out


def json_schema() -> dict[str, Any]:
    """The scenario file format as a JSON Schema (draft 2020-12)."""
    schema = _object_schema(Scenario)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "aif_traffic scenario",
            "description": "A scenario file of aif_traffic (TOML). Cross-field rules (durations in steps "
                           "of 0.2 s, occluders clear of the ego, sites outside occluders) are checked by "
                           "`aif-traffic validate`.", **schema}
