"""What the study needs from each .fmu's modelDescription.xml: its GUID (part of every point's key, so results of
another build are not mistaken for these) and its parameters' types, to check and type the study's values before
any point runs."""
from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET
import zipfile

from .spec import StudyError

TYPES = {"Real": float, "Integer": int, "Boolean": bool, "String": str}


@dataclasses.dataclass(frozen=True)
class Fmu:
    path: str
    guid: str
    parameters: dict  # variable name → its Python type


def read(path) -> Fmu:
    try:
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("modelDescription.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError) as e:
        raise StudyError(f"{path}: not a readable FMU ({e})") from None
    params = {}
    for var in root.iter("ScalarVariable"):
        if var.get("causality") != "parameter":
            continue
        kind = next((TYPES[c.tag] for c in var if c.tag in TYPES), None)
        if kind is not None:
            params[var.get("name")] = kind
    return Fmu(path=str(path), guid=root.get("guid", ""), parameters=params)


def typed(fmus: dict, name: str, value):
    """`value` as the type of parameter `INSTANCE.VARIABLE`; a name no FMU has, or a value of the wrong kind, is a
    StudyError naming it."""
    instance, _, variable = name.partition(".")
    fmu = fmus.get(instance)
    if fmu is None:
        raise StudyError(f"{name}: no FMU instance {instance!r} (have {sorted(fmus)})")
    kind = fmu.parameters.get(variable)
    if kind is None:
        raise StudyError(f"{name}: {fmu.path} has no parameter {variable!r}")
    if kind is float and isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if kind is int and isinstance(value, int) and not isinstance(value, bool):
        return value
    if kind is int and isinstance(value, float) and value.is_integer():
        return int(value)
    if kind is bool and isinstance(value, bool):
        return value
    if kind is str and isinstance(value, str):
        return value
    raise StudyError(f"{name}: {value!r} is not a {kind.__name__}")


def set_argument(name: str, value) -> str:
    """`--set NAME=VALUE` as the master parses it: Booleans as true/false, Reals as the shortest text that reads
    back to the same double."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    else:
        text = repr(value) if isinstance(value, float) else str(value)
    return f"{name}={text}"
