"""A SUMO configuration's files, read as SUMO reads them, and refused when they would write any.

:func:`read_files` takes a ``.sumocfg``'s ``net-file``, ``route-files`` and ``additional-files``
(paths relative to the configuration's folder, as SUMO resolves them; lists separated by commas)
and checks that each exists.  :func:`routes_in` and :func:`vtype_ids` read the routes and vehicle
types those files define, so that the ego's route and the types the package adds can be checked
before SUMO starts.

SUMO configurations are inputs only: an option or an element that makes SUMO write a file is
refused.  SUMO writes any file its configuration names (``<summary-output value="/any/path"/>``, a
detector's ``file="..."`` in an additional file) relative to the configuration's folder, which
would put files outside ``--out`` or overwrite a user's own; the run folder is the only place this
package writes to, and SUMO's outputs are asked for in the scenario's ``world.sumo_options``
(:mod:`aif_traffic.adapters.sumo_options`), whose files go beside the run's CSV.  Refused: every
option in the ``<output>`` section; options named ``*-output``, ``*-dump``, ``*.file``,
``*.output`` or ``*-prefix``, the ``log``/``message-log``/``error-log`` reports and the ``save-*``
options, wherever they sit; and in the route and additional files, any element with a ``file``
attribute.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from aif_traffic.scenario import MAX_FILE_BYTES, ScenarioError, read_text_file

WRITING_OPTIONS = {"log", "log-file", "message-log", "error-log", "output-prefix", "save-configuration",
                   "save-template", "save-schema", "save-commented", "netstate-dump"}
WRITING_SUFFIXES = ("-output", "-dump", ".file", ".files", ".output", "-prefix")
INPUT_LISTS = ("route-files", "additional-files")
TYPE_TAGS = ("vType", "vTypeDistribution")  # elements whose id names a vehicle (or person) type


@dataclass(frozen=True)
class SumoFiles:
    """The input files of a SUMO configuration, resolved against its folder."""

    config: Path
    net: Path
    routes: tuple[Path, ...]
    additionals: tuple[Path, ...]

    @property
    def demand(self) -> tuple[Path, ...]:
        """The route files, then the additional files (both may define routes and types)."""
        return self.routes + self.additionals


def _parse(path: Path, what: str) -> ET.Element:
    text = read_text_file(path, what, limit=64 * MAX_FILE_BYTES)
    try:
        return ET.fromstring(text)
    except ET.ParseError as err:
        raise ScenarioError(str(path), "", f"{what} in well-formed XML ({err})") from None


def _writes(tag: str) -> bool:
    return tag in WRITING_OPTIONS or tag.startswith("save-") or tag.endswith(WRITING_SUFFIXES)


def _options(root: ET.Element) -> dict[str, tuple[str, str]]:
    """Option name -> (its section, its value) of a parsed configuration (the last one wins, as in SUMO)."""
    return {str(o.tag): (str(s.tag), o.get("value") or "") for s in root for o in s}


def _listed(config: Path, value: str) -> tuple[Path, ...]:
    """A comma-separated file list of an option, each path relative to the configuration's folder."""
    return tuple(config.parent / name.strip() for name in value.split(",") if name.strip())


def _existing(config: Path, key: str, paths: tuple[Path, ...]) -> tuple[Path, ...]:
    for path in paths:
        if not path.is_file():
            raise ScenarioError(str(config), key, "files that exist (relative to the configuration's folder)",
                                found=f"no file {path}")
    return paths


def read_files(config: Path) -> SumoFiles:
    """The net, route and additional files of ``config`` (a .sumocfg), each checked to exist;
    a missing option or file is a one-line :class:`ScenarioError` naming the configuration and
    the option (``input/net-file``)."""
    options = _options(_parse(config, "a SUMO configuration (.sumocfg)"))
    if "net-file" not in options or not options["net-file"][1].strip():
        raise ScenarioError(str(config), "input/net-file", "the network's file (<net-file value=\"...\"/>)",
                            found="no net-file option")
    section, value = options["net-file"]
    (net,) = _existing(config, f"{section}/net-file", (config.parent / value.strip(),))
    lists = {}
    for name in INPUT_LISTS:
        section, value = options.get(name, ("input", ""))
        lists[name] = _existing(config, f"{section}/{name}", _listed(config, value))
    return SumoFiles(config, net, lists["route-files"], lists["additional-files"])


def routes_in(files: SumoFiles) -> dict[str, tuple[Path, list[str]]]:
    """Route id -> (the file that defines it, its edge ids) over the route and additional files
    (the first definition of an id wins; SUMO refuses a second one when it loads them)."""
    routes: dict[str, tuple[Path, list[str]]] = {}
    for path in files.demand:
        for element in _parse(path, "a SUMO route or additional file").iter("route"):
            rid = element.get("id")
            if rid and rid not in routes:
                routes[rid] = (path, (element.get("edges") or "").split())
    return routes


def vtype_ids(files: SumoFiles) -> set[str]:
    """The ids of the vehicle and person types (and type distributions) the files define."""
    ids: set[str] = set()
    for path in files.demand:
        root = _parse(path, "a SUMO route or additional file")
        ids.update(e.get("id", "") for tag in TYPE_TAGS for e in root.iter(tag))
    return ids - {""}


# attributes of route and additional file elements that name a file SUMO writes: detectors' and
# meanData's file, a timedEvent's dest (SaveTLSStates...), a calibrator's or a rerouter's output
WRITING_ATTRIBUTES = ("file", "dest", "output")


def check_inputs_only(config: Path) -> None:
    """Raise :class:`ScenarioError` naming the file and the option when ``config`` (a .sumocfg) or
    one of its route or additional files would make SUMO write a file."""
    root = _parse(config, "a SUMO configuration (.sumocfg)")
    for section in root:
        for option in section:
            tag = str(option.tag)
            if _writes(tag):
                raise ScenarioError(str(config), f"{section.tag}/{tag}", "a configuration without output options "
                                    "(SUMO would write the file it names outside the run's output folder; name "
                                    "SUMO's outputs in the scenario's world.sumo_options, written beside the run's CSV)",
                                    option.get("value", ""))
            if section.tag == "output":
                raise ScenarioError(str(config), f"{section.tag}/{tag}", "a configuration without an <output> section "
                                    "(its options go with SUMO's outputs, which the scenario's world.sumo_options "
                                    "name, written beside the run's CSV)", option.get("value", ""))
    for section in root:
        for option in section:
            if option.tag not in INPUT_LISTS:
                continue
            for path in _listed(config, option.get("value") or ""):
                if not path.is_file():
                    continue  # read_files names the missing file
                for element in _parse(path, f"a SUMO {option.tag[:-6]} file").iter():
                    for attribute in WRITING_ATTRIBUTES:
                        if attribute in element.attrib:
                            raise ScenarioError(str(path), f"{element.tag}/{attribute}", f"inputs only (an element "
                                                f"with a {attribute} attribute makes SUMO write that file)",
                                                element.get(attribute))
