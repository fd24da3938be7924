"""A SUMO run's command line: the scenario's extra options (``world.sumo_options``), where SUMO's
outputs go, the fcd-output of ``--fcd`` and the connection (libsumo, or traci to a ``sumo`` or
``sumo-gui`` process).

``world.sumo_options`` is a list of command-line tokens (``["--tripinfo-output", "trips.xml",
"--time-to-teleport", "-1"]``), checked against the option list of the installed SUMO (``sumo
--save-template``: each option's category, type and synonyms) before SUMO starts:

- long option names only (``--net-file``, not ``-n``), each known to SUMO (synonyms such as
  ``--tripinfo`` count as the option they stand for) and given once; ``--name=value`` or
  ``--name value``; a boolean option takes ``true``/``false`` (and SUMO's other spellings) or
  nothing (true); integer, float and time values are checked for their form;
- an option that writes a file (:attr:`SumoOption.writes`: every file option of SUMO's ``output``
  category except the ``*.input-file`` filters, every option whose name ends in ``output``, and
  the reports ``--log`` and ``--message-log``) takes paths relative to the run's folder (the
  folder of its CSV), without ``..`` leaving it, no absolute path (the folder is chosen with
  ``--out`` when the run starts) and no ``:`` (SUMO writes ``HOST:PORT`` to a socket).  Each file
  is written as ``<folder>/<stem>.<name>`` (``seed0.trips.xml`` beside ``seed0.csv``; a
  sub-folder of the name is kept: ``xml/trips.xml`` -> ``<folder>/xml/seed0.trips.xml``), so the
  runs of a batch do not overwrite each other's files;
- options that would break the run or its record are refused (:data:`REFUSED`, each with its
  reason): the configuration and input files (name them in the ``.sumocfg``), the clock
  (``--begin``, ``--end``, ``--step-length``: the run steps 0.2 s from 0), the seed, the TraCI
  server, the contact check's collision settings, the message options the package sets, options
  that print to stdout (the CLI's) and the output prefix and suffix.

A failure is a one-line :class:`~aif_traffic.scenario.ScenarioError` naming the scenario file,
the key (``world.sumo_options[2]``) and what was expected; ``aif-traffic validate`` runs the same
checks as ``run``.

The ``.sumocfg``'s own options are read by SUMO itself at ``validate`` (:func:`check_config_options`:
``sumo -c CONFIG --save-configuration`` into a temporary folder, which parses every option and
stops before loading anything), so that an option the installed SUMO does not know fails there in
one line rather than when the run starts.
"""

from __future__ import annotations

import os
import re
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from aif_traffic.scenario import Scenario, ScenarioError

KEY = "world.sumo_options"
BOOL_TEXT = ("true", "false", "on", "off", "yes", "no", "1", "0", "x", "-")  # SUMO's StringUtils::toBool
TIME_FORM = re.compile(r"^-?(\d+:){1,3}\d+(\.\d*)?$")  # SUMO's H:M:S (and D:H:M:S) times
WRITING_REPORTS = ("log", "message-log")
# options a scenario may not set, with the reason (the package sets them, or they would break the run)
_STDOUT = "SUMO would print to stdout, which is the CLI's"
_NAMES = "outputs are named <stem>.<name> beside the run's CSV"
_CONTACT = "the contact check needs collision.action warn, collision.check-junctions true, collision.mingap-factor 0"
_MESSAGES = "the package reads SUMO's warnings into the log (aif_traffic.adapters.sumo_messages)"
REFUSED_CATEGORIES = {
    "configuration": "the configuration is world.sumo_config",
    "input": "input files belong in the .sumocfg, where SUMO resolves them relative to it",
    "time": "the run steps 0.2 s from 0 for the scenario's duration",
    "traci_server": "the package holds SUMO's only connection",
    "random_number": "the run's seed comes from --seed",
}
REFUSED = {
    "save-configuration": "SUMO would write it and stop", "save-template": "SUMO would write it and stop",
    "save-schema": "SUMO would write it and stop",
    "collision.action": _CONTACT, "collision.check-junctions": _CONTACT, "collision.mingap-factor": _CONTACT,
    "error-log": _MESSAGES, "no-warnings": _MESSAGES,
    "no-step-log": _STDOUT, "step-log.period": _STDOUT, "verbose": _STDOUT, "print-options": _STDOUT,
    "help": _STDOUT, "version": _STDOUT, "duration-log.statistics": _STDOUT,
    "output-prefix": _NAMES, "output-suffix": _NAMES,
    "start": "set by --gui", "quit-on-end": "set by --gui",
}


@dataclass(frozen=True)
class SumoOption:
    """One option of SUMO's: its name, its category (``output``, ``report``, ...) and its type
    (``BOOL``, ``INT``, ``FLOAT``, ``TIME``, ``STR``, ``STR[]``, ``FILE``)."""

    name: str
    category: str
    type: str

    @property
    def writes(self) -> bool:
        """Whether SUMO writes the file(s) this option names."""
        if self.type != "FILE" or self.name.endswith("input-file"):
            return False
        return self.category == "output" or self.name.endswith("output") or self.name in WRITING_REPORTS

    @property
    def refused(self) -> str:
        """Why a scenario may not set this option ("" when it may)."""
        return REFUSED.get(self.name) or REFUSED_CATEGORIES.get(self.category, "")


@dataclass(frozen=True)
class ParsedOption:
    """One checked option of ``world.sumo_options``: SUMO's name for it, its value, the index of
    its token in the list (for error keys) and whether it writes files (its value: relative names)."""

    name: str
    value: str
    index: int
    writes: bool


@dataclass(frozen=True)
class SumoRun:
    """How a SUMO world runs besides its scenario: where SUMO writes and through what.

    folder: the run's folder (its CSV's) for SUMO's outputs and the message log, None when the run
    writes nothing (then ``world.sumo_options`` may name no output); stem: the CSV's stem, the
    first part of every output's name (``seed0``); fcd: also write SUMO's fcd-output to
    :attr:`fcd_path`; gui: run in ``sumo-gui`` (needs a display); traci: through traci and a SUMO
    process instead of libsumo in this process (implied by gui; the same world, a different
    connection)."""

    folder: Path | None = None
    stem: str = "run"
    fcd: bool = False
    gui: bool = False
    traci: bool = False

    @classmethod
    def beside(cls, csv: str | Path, **kwargs) -> "SumoRun":
        """The run whose CSV is ``csv``: its folder and stem."""
        csv = Path(csv)
        return cls(folder=csv.parent, stem=csv.stem, **kwargs)

    def output(self, name: str) -> Path:
        """``<folder>/<sub-folders of name>/<stem>.<file name>`` of a relative output ``name``."""
        if self.folder is None:
            raise ValueError("a SumoRun without a folder has no outputs")
        rel = PurePosixPath(name)
        return self.folder.joinpath(*rel.parent.parts, f"{self.stem}.{rel.name}")

    @property
    def fcd_path(self) -> Path:
        """Where ``--fcd`` writes SUMO's fcd-output: ``<stem>.fcd.xml`` beside the CSV."""
        return self.output("fcd.xml")

    @property
    def binary(self) -> str:
        return "sumo-gui" if self.gui else "sumo"

    @property
    def connection(self) -> str:
        return "traci" if self.gui or self.traci else "libsumo"


NO_DISPLAY = ("--gui needs a display for sumo-gui, and neither $DISPLAY nor $WAYLAND_DISPLAY is set (run without "
              "--gui; --fcd keeps SUMO's trajectories for later)")


class NoDisplayError(ScenarioError):
    """``--gui`` where there is no display: one line (:data:`NO_DISPLAY`), exit status 2."""

    def __init__(self):
        ValueError.__init__(self, NO_DISPLAY)
        self.source, self.key, self.expected, self.got, self.found = "--gui", "", "a display", None, ""

    def __reduce__(self):
        return (NoDisplayError, ())


def check_display(run: SumoRun | None) -> None:
    """Raise :class:`NoDisplayError` for a ``gui`` run where neither $DISPLAY nor $WAYLAND_DISPLAY is set."""
    if run is not None and run.gui and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise NoDisplayError()


def sumo_binary(name: str = "sumo") -> str:
    """The path of SUMO's binary ``name`` (``sumo``, ``sumo-gui``), found as sumolib finds it."""
    import sumolib

    return str(sumolib.checkBinary(name))


def option_table(binary: str | None = None) -> dict[str, SumoOption]:
    """Every option of the installed SUMO by its name and each of its long synonyms, from
    ``sumo --save-template stdout`` (about 60 ms)."""
    try:
        proc = subprocess.run([binary or sumo_binary(), "--save-template", "stdout"], capture_output=True,
                              text=True, timeout=60, check=True)
        root = ET.fromstring(proc.stdout[proc.stdout.index("<sumoConfiguration"):])
    except (OSError, ValueError, ET.ParseError, subprocess.SubprocessError) as err:
        raise ScenarioError(KEY, "", "SUMO's option list (sumo --save-template stdout)",
                            found=" ".join(str(err).split())) from None
    table: dict[str, SumoOption] = {}
    for section in root:
        for element in section:
            option = SumoOption(str(element.tag), str(section.tag), element.get("type", "STR"))
            for name in [option.name] + (element.get("synonymes") or "").split():
                if len(name) > 1:  # single letters are SUMO's short options (refused)
                    table.setdefault(name, option)
    return table


UNKNOWN_OPTION = re.compile(r"No option with the name '([^']+)' exists")
SUMO_ERROR = re.compile(r"^Error: (.*)$", re.MULTILINE)


def _option_key(config: Path, name: str) -> str:
    """``section/name`` of the option element ``name`` in the configuration (``name`` alone when
    it is not an element there)."""
    try:
        root = ET.parse(config).getroot()
    except (OSError, ET.ParseError):
        return name
    return next((f"{section.tag}/{name}" for section in root for option in section if option.tag == name), name)


def check_config_options(config: Path, binary: str | None = None) -> None:
    """Let the installed SUMO read the configuration's options (``sumo -c CONFIG
    --save-configuration`` into a temporary folder, removed after: SUMO parses every option and
    stops before it loads the net), and raise a one-line :class:`ScenarioError` naming the file
    and the option it does not know (or SUMO's reason) when it cannot.  sumo-gui's own options
    (``start``, ``delay``, ...) pass, as ``sumo`` accepts them; an option of another build or
    version (``osg-view`` of SUMO's 3D view) does not: the run would fail on it."""
    binary = binary or sumo_binary()
    with tempfile.TemporaryDirectory(prefix="aif-traffic-check-") as tmp:
        try:
            proc = subprocess.run([binary, "-c", str(config), "--save-configuration", str(Path(tmp) / "check.sumocfg")],
                                  capture_output=True, text=True, timeout=60, cwd=tmp)
        except (OSError, subprocess.SubprocessError) as err:
            raise ScenarioError(str(config), "", "a configuration SUMO reads", found=" ".join(str(err).split())) from None
    if proc.returncode == 0:
        return
    text = proc.stdout + proc.stderr
    unknown = UNKNOWN_OPTION.search(text)
    version = _version(text) or _version(subprocess.run([binary, "--version"], capture_output=True, text=True,
                                                        timeout=60).stdout)
    if unknown:
        raise ScenarioError(str(config), _option_key(config, unknown.group(1)),
                            f"an option the installed SUMO{version} knows (it cannot load this configuration: "
                            f"{unknown.group(0)})")
    reasons = [m.strip() for m in SUMO_ERROR.findall(text) if not m.startswith("Could not load configuration")]
    raise ScenarioError(str(config), "", f"a configuration the installed SUMO{version} can load",
                        found="; ".join(reasons) or f"exit status {proc.returncode}")


def _version(text: str) -> str:
    """" 1.28.0" from SUMO's banner in ``text`` ("" without one)."""
    found = re.search(r"Eclipse SUMO \w+ (?:Version )?v?(\d[\w.+-]*)", text)
    return f" {found.group(1)}" if found else ""


def _value_error(option: SumoOption, value: str) -> str:
    """Why ``value`` is not of the option's type ("" when it is)."""
    if option.type == "BOOL":
        return "" if value.lower() in BOOL_TEXT else "true or false"
    try:
        if option.type == "INT":
            int(value)
        elif option.type == "FLOAT":
            float(value)
        elif option.type == "TIME" and not TIME_FORM.match(value):
            float(value)
    except ValueError:
        return {"INT": "an integer", "FLOAT": "a number", "TIME": "a time in s (or H:M:S)"}[option.type]
    return ""


def _output_paths(source: str, key: str, value: str) -> tuple[str, ...]:
    """The relative file names of a writing option's value (a comma-separated list), checked."""
    names = [v.strip() for v in value.split(",")]
    for name in names:
        rel = PurePosixPath(name)
        norm = os.path.normpath(name)
        bad = ("an empty name" if not name else "an absolute path" if rel.is_absolute() or name.startswith("~")
               else "a path that leaves it" if norm == ".." or norm.startswith("../")
               else "a ':' (SUMO writes HOST:PORT to a socket)" if ":" in name
               else "a backslash" if "\\" in name else "")
        if bad:
            raise ScenarioError(source, key, "a file name relative to the run's folder (the folder of its CSV under "
                                "--out), without '..' leaving it", found=f"{bad}: {name!r}")
    return tuple(names)


def parse_options(scenario: Scenario, table: dict[str, SumoOption] | None = None) -> tuple[ParsedOption, ...]:
    """``world.sumo_options`` checked (see the module's docstring); ``()`` without options (SUMO's
    option list is then not read)."""
    tokens = list(scenario.world.sumo_options)
    if not tokens:
        return ()
    table = option_table() if table is None else table
    source, out, seen, i = scenario.source, [], {}, 0
    while i < len(tokens):
        token, key = tokens[i], f"{KEY}[{i}]"
        if not token.startswith("--") or len(token) < 4:
            raise ScenarioError(source, key, "a long SUMO option, --name (short options such as -n are not taken), "
                                "or the value of the option before it", token)
        name, eq, value = token[2:].partition("=")
        option = table.get(name)
        if option is None:
            raise ScenarioError(source, key, "an option of the installed SUMO (sumo --help lists them)", token)
        if option.refused:
            raise ScenarioError(source, key, f"an option a scenario may set (not --{option.name}: "
                                f"{option.refused})", token)
        if option.name in seen:
            raise ScenarioError(source, key, f"each option once (--{option.name} is also {KEY}[{seen[option.name]}])",
                                token)
        seen[option.name] = i
        if not eq:
            has_value = i + 1 < len(tokens) and (option.type != "BOOL" or tokens[i + 1].lower() in BOOL_TEXT)
            if option.type != "BOOL" and not has_value:
                raise ScenarioError(source, key, f"a value after --{option.name} ({option.type})", found="none")
            value = tokens[i + 1] if has_value else "true"
            i += 1 if has_value else 0
        problem = _value_error(option, value)
        if problem:
            raise ScenarioError(source, key, f"--{option.name}: {problem}", value)
        if option.writes:
            _output_paths(source, key, value)
        out.append(ParsedOption(option.name, value, int(key[len(KEY) + 1:-1]), option.writes))
        i += 1
    return tuple(out)


def option_arguments(scenario: Scenario, options: tuple[ParsedOption, ...], run: SumoRun) -> list[str]:
    """The command-line arguments of the checked ``options`` for ``run``: each output's path
    under the run's folder (:meth:`SumoRun.output`, sub-folders made), then the fcd-output of
    ``run.fcd``.  A run without a folder refuses options that write, and ``--fcd`` refuses a
    scenario's own ``--fcd-output``."""
    for option in options:  # all checked before a folder is made
        key = f"{KEY}[{option.index}]"
        if option.writes and run.folder is None:
            raise ScenarioError(scenario.source, key, "a run with an output folder for SUMO's outputs (aif-traffic "
                                "run or batch; SumoRun(folder=...) in Python)", f"--{option.name}")
        if run.fcd and option.name == "fcd-output":
            raise ScenarioError(scenario.source, key, f"no --fcd-output with --fcd (which writes {run.fcd_path.name})",
                                f"--{option.name}")
    args: list[str] = []
    for option in options:
        value = option.value
        if option.writes:
            paths = [run.output(name.strip()) for name in value.split(",")]
            for path in paths:
                path.parent.mkdir(parents=True, exist_ok=True)
            value = ",".join(str(p) for p in paths)
        args += [f"--{option.name}", value]
    if run.fcd:
        run.fcd_path.parent.mkdir(parents=True, exist_ok=True)
        args += ["--fcd-output", str(run.fcd_path)]
    return args


__all__ = ["NO_DISPLAY", "NoDisplayError", "ParsedOption", "SumoOption", "SumoRun", "check_display", "option_arguments", "option_table",
           "parse_options", "sumo_binary"]
