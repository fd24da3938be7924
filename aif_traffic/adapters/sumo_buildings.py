"""The buildings of a SUMO configuration: its additional files' polygons as walls that block sight.

SUMO keeps buildings as ``<poly>`` shapes in additional files (polyconvert writes them from
OpenStreetMap with types such as ``building`` or ``building.yes``; netconvert's
``--polygon-output`` too).  :func:`building_walls` reads every polygon of the configuration's
additional files with sumolib (``sumolib.shapes.polygon.read``) whose type is ``building`` or
begins with ``building.``, and returns its edges, closed, as walls for
:func:`aif_traffic.geometry.segments_cross_walls`.  Shapes are in SUMO's frame (x east, y north
[m]), the net's frame: the traffic world's road frame, so nothing is shifted or mirrored.
"""

from __future__ import annotations

import numpy as np

from aif_traffic import geometry
from aif_traffic.scenario import ScenarioError
from aif_traffic.sumo_config import SumoFiles

BUILDING = "building"


def is_building(kind: str) -> bool:
    """A polygon type that names a building: ``building`` or ``building.<anything>``."""
    return kind == BUILDING or kind.startswith(BUILDING + ".")


def building_walls(files: SumoFiles) -> np.ndarray:
    """(W, 4) walls [x0, y0, x1, y1] [m] of every building polygon of the additional files (none:
    (0, 4)); an unreadable file is a one-line ScenarioError naming it."""
    from sumolib.shapes import polygon

    walls = [np.zeros((0, 4))]
    for path in files.additionals:
        try:
            shapes = polygon.read(str(path))
        except KeyError as err:  # sumolib's reader needs the attribute
            raise ScenarioError(str(path), "poly", f"polygons with the attribute {err} (sumolib reads none without it)",
                                found="a polygon without it") from None
        except Exception as err:  # noqa: BLE001 - sumolib's SAX parser raises several kinds
            raise ScenarioError(str(path), "", f"an additional file sumolib can read ({' '.join(str(err).split())})") \
                from None
        walls += [geometry.polygon_walls(p.shape) for p in shapes if is_building(p.type or "")]
    return np.concatenate(walls)


__all__ = ["BUILDING", "building_walls", "is_building"]
