"""Regenerate the SUMO networks of sumo_nets/ and their generated traffic with SUMO's own tools.

    python sumo_nets/make_nets.py              # every net
    python sumo_nets/make_nets.py spider bus_stop

Each net is made from the configuration files kept beside it, with the netgenerate, netconvert
and randomTrips.py of the installed eclipse-sumo package (found at run time through
``sumo.SUMO_HOME``; nothing is downloaded):

- grid:     netgenerate -c grid.netgcfg (plain nodes and edges), netconvert -c grid.netccfg
- spider:   netgenerate -c spider.netgcfg
- random:   netgenerate -c random.netgcfg (seed 7), then randomTrips.py (seeds 7, 8, 9) for the
            background cars, bicycles and persons (random.trips.xml, random.bikes.xml,
            random.persons.xml)
- bus_stop: netconvert -c bus_stop.netccfg (hand-written nodes, edges and connections)

The route files of grid, spider and bus_stop (flows) and bus_stop's additional file (its bus
stop) are written by hand and are not touched.  The outputs are committed; this script makes them
again, byte for byte apart from the tools' dated header comments, with the same SUMO version.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
TRIPS_END = 900  # [s] of generated traffic (a scenario's warm-up and duration fit well inside)

# per net: the steps, each (tool, arguments) run in the net's folder; tool is a binary of SUMO's
# bin/ or a script of its tools/
RECIPES: dict[str, list[tuple[str, list[str]]]] = {
    "grid": [("netgenerate", ["-c", "grid.netgcfg"]), ("netconvert", ["-c", "grid.netccfg"])],
    "spider": [("netgenerate", ["-c", "spider.netgcfg"])],
    "random": [
        ("netgenerate", ["-c", "random.netgcfg"]),
        ("randomTrips.py", ["-n", "random.net.xml", "-o", "random.trips.xml", "-r", "random.trips.rou.xml",
                            "--seed", "7", "--period", "2.5", "--end", str(TRIPS_END), "--fringe-factor", "10",
                            "--min-distance", "150", "--vehicle-class", "passenger", "--prefix", "car",
                            "--validate", "--trip-attributes", 'departLane="best"']),
        ("randomTrips.py", ["-n", "random.net.xml", "-o", "random.bikes.xml", "-r", "random.bikes.rou.xml",
                            "--seed", "8", "--period", "30", "--end", str(TRIPS_END), "--fringe-factor", "10",
                            "--min-distance", "150", "--vehicle-class", "bicycle", "--prefix", "bike", "--validate"]),
        ("randomTrips.py", ["-n", "random.net.xml", "-o", "random.persons.xml", "-r", "random.persons.rou.xml",
                            "--seed", "9", "--period", "8", "--end", str(TRIPS_END), "--pedestrians",
                            "--max-distance", "400", "--prefix", "ped", "--validate"]),
    ],
    "bus_stop": [("netconvert", ["-c", "bus_stop.netccfg"])],
}
SCRATCH = ("random.trips.rou.xml", "random.bikes.rou.xml", "random.persons.rou.xml",
           "random.trips.rou.alt.xml", "random.bikes.rou.alt.xml", "random.persons.rou.alt.xml")


def sumo_home() -> Path:
    """The installed eclipse-sumo package's SUMO_HOME (bin/ and tools/)."""
    try:
        import sumo
    except ImportError:
        raise SystemExit("make_nets: the eclipse-sumo package is not installed (pip install 'aif_traffic[sumo]')")
    return Path(sumo.SUMO_HOME)


def command(home: Path, tool: str, args: list[str]) -> list[str]:
    if tool.endswith(".py"):
        return [sys.executable, str(home / "tools" / tool), *args]
    return [str(home / "bin" / tool), *args]


def make(name: str, home: Path) -> None:
    folder = HERE / name
    for tool, args in RECIPES[name]:
        done = subprocess.run(command(home, tool, args), cwd=folder, capture_output=True, text=True)
        if done.returncode:
            raise SystemExit(f"make_nets: {name}: {tool} failed:\n{done.stderr.strip()}")
    for scratch in SCRATCH:  # randomTrips' validated routes: SUMO routes the trips itself at insertion
        (folder / scratch).unlink(missing_ok=True)


def main(argv: list[str]) -> int:
    names = argv or list(RECIPES)
    unknown = [n for n in names if n not in RECIPES]
    if unknown:
        raise SystemExit(f"make_nets: unknown net {unknown[0]!r} (known: {', '.join(RECIPES)})")
    home = sumo_home()
    for name in names:
        make(name, home)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
