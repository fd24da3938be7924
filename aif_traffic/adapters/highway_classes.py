"""highway-env's vehicle classes as they were defined, before any environment changed them.

Some of highway-env's environments set class attributes of its vehicle models while they build a
scene: intersection-v0 sets ``DISTANCE_WANTED``, ``COMFORT_ACC_MAX`` and ``COMFORT_ACC_MIN`` of its
``other_vehicles_type`` (``IDMVehicle`` unless configured) at every reset.  The change outlives
the environment, so in one process a highway-v0 run after an intersection-v0 run had other IDM
cars than the same run alone: the same scenario and seed gave another CSV.

:func:`restore_vehicle_classes`, called by the highway-env worlds before every reset, puts the
upper-case attributes of every vehicle class highway-env defines (``highway_env.vehicle``'s
``Vehicle`` and its subclasses there) back to what they were when this module was first
imported, and removes those set on a class since then; an environment that sets them in its
reset (intersection-v0) still sets them for its own scene.  Values a user gives these classes on
purpose are to be given before the first world is made, or through the environment's config.
"""

from __future__ import annotations

import highway_env  # noqa: F401  (imports every vehicle model highway-env ships)
from highway_env.vehicle.kinematics import Vehicle


def _highway_env_classes(root: type) -> list[type]:
    """``root`` and its subclasses defined in highway-env itself."""
    out, todo = [], [root]
    while todo:
        cls = todo.pop()
        if cls.__module__.startswith("highway_env.") and cls not in out:
            out.append(cls)
        todo.extend(cls.__subclasses__())
    return out


def _tunables(cls: type) -> dict[str, object]:
    """The upper-case class attributes ``cls`` defines itself (not inherited)."""
    return {k: v for k, v in vars(cls).items() if k.isupper()}


_DEFINED = {cls: _tunables(cls) for cls in _highway_env_classes(Vehicle)}


def restore_vehicle_classes() -> None:
    """Every recorded class's upper-case attributes as recorded, none added (see the module)."""
    for cls, defined in _DEFINED.items():
        for name in set(_tunables(cls)) - set(defined):
            delattr(cls, name)
        for name, value in defined.items():
            if vars(cls).get(name, object()) is not value:
                setattr(cls, name, value)
