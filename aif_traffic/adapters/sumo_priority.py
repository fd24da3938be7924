"""Which seen SUMO vehicles give way to the ego at the junction ahead (``RoadUser.gives_way``).

A vehicle seen on the incoming lane of an approach to the ego's route (:mod:`sumo_approaches`:
a link of a junction the route passes whose internal lanes cross or merge into the route), whose
next link (``traci.vehicle.getNextLinks``) is that approach's link, gives way to the ego where
SUMO's right of way says it must (:func:`sumo_approaches.gives_way`: red for it, or a minor state
where the junction's logic makes it yield to the ego's link and not the ego's to it), the ego has
not passed where the two links meet and that point is within ``REACH`` m ahead of it, and the
vehicle can still stop within ``OVERSHOOT`` m past its stop line (its lane's end) braking at no
more than its own deceleration (its vType's ``decel``, SUMO's 4.5 m/s² by default: what SUMO's
driver brakes at to let a priority vehicle pass; measured, a car that needed 4.7 m/s² to stop at
its line braked at 4.5 m/s² and stopped with its front 1.5 m into the junction, short of the
conflict).

Measured here (a netconvert cross junction, the ego moved by ``moveToXY`` + ``setSpeed`` with
speed mode 0, as the traffic world moves it, and a SUMO car timed to meet it): SUMO's car on a
minor link (priority junction, state ``m``), a right-before-left link from the ego's left (``=``)
and a left turn against the ego's straight green (``g``) slows to 0.0, 3.6 and 0.0 m/s for the
ego -- as for a plain SUMO vehicle in its place (0.0, 2.7, 0.0 m/s) -- where alone it keeps
6.0-6.4 m/s through the junction.  But SUMO's car yields to the ego's *approach*: with the ego
standing at its line it goes (it slowed to 6.4 m/s and drove through); once the ego pulls away
while the car can still stop, it stops.  So the flag says "it would stop for an ego that comes
now", not "it stops": the driver's model uses it only to drop the keep-speed copy of such a
vehicle seen braking (:meth:`TrafficModel.vehicles_may_go_on`), never to predict a stop the
vehicle has not begun.

Pure logic on the approaches' links; the caller reads TraCI.
"""

from __future__ import annotations

from aif_traffic.adapters.sumo_approaches import REACH, ApproachLink, gives_way

OVERSHOOT = 1.0  # [m] past its stop line a vehicle giving way must be able to stop by (SUMO's stopped 1.5 m in)


def approach_lanes(links: tuple[ApproachLink, ...]) -> frozenset[str]:
    """The incoming lanes of the approaches (a vehicle elsewhere gives way to no one here)."""
    return frozenset(ln.lane for ln in links)


def gives_way_to_ego(links: tuple[ApproachLink, ...], lane: str, via: str, state: str, room: float, speed: float,
                     decel: float, s: float, half_length: float) -> bool:
    """Whether a vehicle on ``lane`` whose next link goes by the internal lane ``via`` in SUMO state
    ``state`` gives way to the ego (see the module docstring): ``room`` [m] from its front to its
    stop line, ``speed`` [m/s], ``decel`` [m/s^2] its vType's deceleration; the ego's centre at
    ``s`` [m] along its route, ``half_length`` [m] half its length."""
    if lane.startswith(":") or not via or room <= 0.0:
        return False
    if speed * speed > 2.0 * max(decel, 0.0) * (room + OVERSHOOT):
        return False
    for ln in links:
        if ln.lane == lane and ln.via == via and s - half_length <= ln.meets <= s + REACH and gives_way(ln, state):
            return True
    return False


__all__ = ["OVERSHOOT", "approach_lanes", "gives_way_to_ego"]
