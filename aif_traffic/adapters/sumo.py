"""SUMO backend through libsumo: one simulation per process, the ego driven every 0.2 s step.

The ego's true dynamics are integrated here with :mod:`aif_traffic.kinematics` (the same process
as on highway-env) and imposed on SUMO with ``moveToXY(..., keepRoute=2)`` and ``setSpeed``, so
that SUMO's other road users see it and react to it.  The world's sensor reads the occluders back
from the simulation every step (stopped and parked vehicles as oriented boxes from their position,
angle, length and width) and the pedestrians from its persons, and applies the same line-of-sight
geometry as the highway backend.

Contact: after every SUMO step the ego counts as touching something when SUMO reports a collision
of the ego (``simulation.getCollisions()``, persons included: on the crossing, a junction, only
with ``--collision.check-junctions``; ``--collision.mingap-factor 0`` so that only physical
contact counts) or when the ego's body overlaps the body of a SUMO person (each side at least
:data:`~aif_traffic.geometry.MIN_BODY_SIZE`) or vehicle by our own geometric check, at
:data:`CONTACT_FRAMES` frames per step interpolated between the step's start and end (the 15 Hz
of the highway backend), so that a contact SUMO misses (vehicles in other lanes, a person between
two steps) is still counted; a road user that moved sideways by more than :data:`LANE_JUMP` in the
step changed lanes at once, as SUMO's lane changes are by default, and is checked where it was
until the step's last frame and where it is at that frame.  The first contact latches ``collision`` and the ego's speed then
(``contact_speed``); from then on the ego stops.

Frames (:class:`~aif_traffic.adapters.sumo_net.RoadFrame`): on a route whose ego lane runs along
SUMO's +x at one y (the shipped networks), SUMO x is the road's x and SUMO y is the road's y plus
``lane_offset`` (the ego lane's centre in the network, read from the net); on any other route the
road frame is the route's lane frame (x the arc length along its centre line from its start, y to
its left, headings relative to the centre line's; the ego and the occluders are imposed with
``keepRoute=3``, on their route).  Scenario 1's sites and occluders are given in the road frame
and its line of sight is computed there, by the world's sensor as by the driver's model (on the
straight stretch of a site that is SUMO's geometry; before a turn the frame straightens the
corner).  SUMO positions are of the front bumper and its angle is degrees clockwise from north:
angle = 90 - degrees(SUMO heading).  The ego leaves SUMO once its front passes its route's end.

Files: the configuration's own net, route and additional files, and the ego's route from the
scenario (``ego.route`` / ``ego.edges``, checked against the net by
:func:`aif_traffic.adapters.sumo_net.prepare`, which ``aif-traffic validate`` runs too).  The
vehicle types the worlds use (:data:`PROJECT_TYPES`: ``ego``, ``parked`` for the occluders,
``walker`` for the pedestrians) are added when SUMO starts, unless the configuration's files define
a type of that id: then theirs is used as it is.

Run: a :class:`~aif_traffic.adapters.sumo_options.SumoRun` gives a world its run's folder (the
files of ``world.sumo_options`` and of ``--fcd`` are written there, beside the CSV), SUMO's message
log (:mod:`aif_traffic.adapters.sumo_messages`: SUMO's warnings in Python's log, as they happen under libsumo) and its
connection: libsumo in this process, or traci to a ``sumo`` or ``sumo-gui`` process (``--gui``);
the world is the same either way.
"""

from __future__ import annotations

import contextlib
import io
import logging
import math
import subprocess
from abc import ABC, abstractmethod

import numpy as np

from aif_traffic import geometry
from aif_traffic.adapters.base import WorldCheck
from aif_traffic.adapters.sumo_buildings import building_walls, road_walls
from aif_traffic.adapters.sumo_lights import RedLightRuns, light_states
from aif_traffic.adapters.sumo_messages import SumoMessages, capturing
from aif_traffic.adapters.sumo_net import NEAR_ROUTE, SumoSetup, prepare, with_sites
from aif_traffic.adapters.sumo_users import SENSOR_RANGE, SumoRoadUsers, SumoUser
from aif_traffic.adapters.sumo_options import SumoRun, check_display, option_arguments, sumo_binary
from aif_traffic.kinematics import step_bicycle, step_point_mass, steering_noise_scale
from aif_traffic.models.glance import SETTLED, dwell_after, glance_noise
from aif_traffic.records import Action, GroundTruth, Observation, RoadUser
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario, ScenarioError

EGO = "ego"
EGO_ROUTE = "aif_ego_route"  # the ego's route as added to SUMO (its edges from ego.edges or the route files)
NAN = float("nan")
CONTACT_FRAMES = 3  # geometric contact checks per 0.2 s step (15 Hz, as highway-env's frames)
CONTACT_RADIUS = 25.0  # [m], road users whose reference point is farther from the ego's centre are not checked
LANE_JUMP = 1.0  # [m] sideways in one 0.2 s step (5 m/s): a road user moving more changed lanes at once (SUMO's default)
STRAIGHT_WAIT = 1e6  # [s] the waiting stage of a person who walks straight across under moveToXY
# the types the worlds add when the files define none of that id: (SUMO type copied, setter -> value [m])
PROJECT_TYPES = {
    "ego": ("DEFAULT_VEHTYPE", {"Length": EGO_LENGTH, "Width": EGO_WIDTH, "MinGap": 0.0}),
    "parked": ("DEFAULT_VEHTYPE", {"Length": 5.0, "Width": 2.0, "MinGap": 0.0}),  # each occluder sets its size
    "walker": ("DEFAULT_PEDTYPE", {"Length": 0.6, "Width": 0.6}),
}
log = logging.getLogger(__name__)


def _start_process(traci, cmd: list[str]) -> None:
    """Start a SUMO process and connect traci to it on a free port (a process that fails is not
    started again), its stdout and traci's own prints ("Retrying in 1 seconds") kept off ours
    (logged at DEBUG); SUMO's warnings come through the message log."""
    from sumolib.miscutils import getFreeSocketPort

    said = io.StringIO()
    try:
        with contextlib.redirect_stdout(said):
            traci.start(cmd, port=getFreeSocketPort(), stdout=subprocess.DEVNULL)
    finally:
        if said.getvalue().strip():
            log.debug("traci: %s", " ".join(said.getvalue().split()))


class SumoBusyError(RuntimeError):
    """libsumo runs one simulation per process: a second concurrent start is refused."""


class SumoWorld(ABC):
    """A scenario on SUMO.  Subclasses give the ego's dynamics and the world's sensor:
    :class:`SumoOcclusionWorld` (Scenario 1), :class:`SumoGazeWorld` (Scenario 2) and
    :class:`~aif_traffic.adapters.sumo_traffic.SumoTrafficWorld` (the traffic model)."""

    backend = "sumo"
    dt = DT
    _running: "SumoWorld | None" = None  # libsumo's one simulation per process

    default_config = "sumo_nets/occlusion/occlusion.sumocfg"

    def __init__(self, scenario: Scenario, run: SumoRun | None = None):
        self.scenario = scenario
        self.setup: SumoSetup = prepare(scenario, self.default_config)
        for warning in self.setup.warnings:
            log.warning(warning)
        self.config, self.net_file, self.net = self.setup.files.config, self.setup.files.net, self.setup.net
        self.route = self.setup.route
        self.lane_offset = self.route.lane_offset
        self.road = self.route.frame  # road frame <-> SUMO's
        self.half_width = scenario.world.lane_width / 2.0
        self.t = 0.0
        self._started = False
        self.red_lights = RedLightRuns()  # the worlds that drive through lights step it (sumo_lights)
        self._init_run(run)

    @property
    def red_light_runs(self) -> int:
        """The steps of this run so far in which the ego's front crossed a red light's stop line."""
        return self.red_lights.count

    def _init_run(self, run: SumoRun | None) -> None:
        """Where SUMO writes and through what (:class:`SumoRun`; none: libsumo, no outputs), and
        the scenario's checked ``world.sumo_options`` as SUMO's arguments for it."""
        self.run = SumoRun() if run is None else run
        check_display(self.run)
        self.sumo_arguments = option_arguments(self.scenario, self.setup.options, self.run)
        self._messages: SumoMessages | None = None

    @classmethod
    def check(cls, scenario: Scenario) -> WorldCheck:
        """Check the scenario's SUMO files and the ego's route against the net without starting
        SUMO (``aif-traffic validate``): a :class:`ScenarioError` on the first problem, else the
        scenario as the world runs it and the warnings (one line each)."""
        return cls._checked(scenario, prepare(scenario, cls.default_config))

    @staticmethod
    def _checked(scenario: Scenario, setup: SumoSetup) -> WorldCheck:
        return WorldCheck(with_sites(scenario, setup), tuple(setup.warnings), setup.route.axes)

    # -- SUMO's side of the scene ---------------------------------------------------------------
    def _add_types(self) -> None:
        """Add the :data:`PROJECT_TYPES` the configuration's files do not define (theirs win)."""
        vt = self.traci.vehicletype
        for tid, (base, sizes) in PROJECT_TYPES.items():
            if tid in self.setup.types:
                continue
            vt.copy(base, tid)
            for setter, value in sizes.items():
                getattr(vt, "set" + setter)(tid, value)
        if "ego" in self.setup.types and (vt.getLength("ego"), vt.getWidth("ego")) != (EGO_LENGTH, EGO_WIDTH):
            log.warning("%s: vType 'ego' of the files is %g x %g m; the ego's body is %g x %g m in the contact check",
                        self.config.name, vt.getLength("ego"), vt.getWidth("ego"), EGO_LENGTH, EGO_WIDTH)

    def _add_vehicle(self, vid: str, type_id: str, **kwargs: str) -> None:
        """Add a vehicle on the ego's route now; SUMO's refusal is a one-line ScenarioError."""
        try:
            self.traci.vehicle.add(vid, EGO_ROUTE, typeID=type_id, depart="now", **kwargs)
        except Exception as err:  # noqa: BLE001 - libsumo raises TraCIException
            raise ScenarioError(str(self.config), "", f"a configuration in which the vehicle {vid!r} can be added on "
                                f"the ego's route {' '.join(self.route.edges)} ({' '.join(str(err).split())})") from None

    def _add_occluders(self) -> None:
        """One parked vehicle per occluder of the scenario (none with occluders = "from_simulation"),
        of a copy of the type ``parked`` sized as the occluder [m] and of SUMO's class ``ignoring``
        (the road-user record keeps the type's own class): SUMO maps it onto the lane where it
        stands, a bus bay or a parking lane closed to the type's class included, where it cannot
        map a vehicle the lane forbids (that vehicle is off every lane, and SUMO crashes writing
        fcd-output)."""
        vt = self.traci.vehicletype
        self._occluders = []
        self._occluder_classes: dict[str, str] = {}  # per occluder in a route frame: its type's own class
        occluders = [] if self.scenario.world.occluders_from_simulation else self.scenario.world.occluders
        for k, o in enumerate(occluders):
            vid, tid = f"occluder{k}", f"occluder{k}_type"
            vt.copy("parked", tid)
            vt.setLength(tid, o.length)
            vt.setWidth(tid, o.width)
            self._occluder_classes[vid] = vt.getVehicleClass(tid)
            vt.setVehicleClass(tid, "ignoring")
            self._add_vehicle(vid, tid, departSpeed="0")
            self._occluders.append((vid, o))

    def _check_occluders(self) -> None:
        """After the first step: every occluder stands on a lane of SUMO's net beside the ego's
        (a parking lane, a bus bay, a sidewalk), one line naming the first that does not: off
        every lane, or on a lane the ego drives, where SUMO, which compares the vehicles of one
        lane along it only, would count the ego passing it as a collision whatever the gap beside
        it."""
        for k, (vid, o) in enumerate(self._occluders):
            lane = self.traci.vehicle.getLaneID(vid)
            where = f"x = {o.x:g}, y = {o.y:g} m (road frame)"
            if not lane:
                raise ScenarioError(self.scenario.source, f"world.occluders[{k}]", "a place on a lane of the ego's "
                                    f"route SUMO can put a parked vehicle on ({' '.join(self.route.edges)})",
                                    found=f"{where}, off every lane")
            if lane in self.route.lanes:
                raise ScenarioError(self.scenario.source, f"world.occluders[{k}]", "a place on a lane beside the "
                                    "ego's (a parking lane, a bus bay, a sidewalk: SUMO counts the ego passing a "
                                    "vehicle on its own lane as a collision)", found=f"{where}, on {lane}")

    def _add_ego(self) -> None:
        """The ego on its route, at depart_pos when set, at its start speed [m/s]."""
        ego = self.scenario.ego
        depart = {} if ego.depart_pos is None else {"departPos": str(ego.depart_pos)}
        self._add_vehicle(EGO, "ego", departSpeed=str(self.route.start_speed), **depart)

    # -- life cycle -----------------------------------------------------------------------------
    def _start(self, seed: int):
        """Start SUMO on the configuration (seeded by ``seed``; one simulation per process) through
        the run's connection -- libsumo in this process, or traci to a ``sumo`` or ``sumo-gui``
        process (:class:`SumoRun`) -- and return its module (the same API either way)."""
        if SumoWorld._running is not None and SumoWorld._running is not self:
            raise SumoBusyError("libsumo already runs a simulation in this process; close that world first "
                                "(batches run one process per run)")
        if self._started:
            self._close_simulation()
        if self.run.connection == "traci":
            import traci
        else:
            import libsumo as traci
        self._messages = SumoMessages(self.run.folder, self.run.stem, live=self.run.connection != "traci")
        binary = sumo_binary(self.run.binary) if self.run.connection == "traci" else "sumo"
        gui = ["--start", "true", "--quit-on-end", "true"] if self.run.gui else []
        cmd = [binary, "-c", str(self.config), "--step-length", str(DT), "--collision.action", "warn",
               "--collision.check-junctions", "true", "--collision.mingap-factor", "0", "--seed", str(seed),
               "--no-step-log", "true", *self._messages.arguments(), "--begin", "0", *gui, *self.sumo_arguments]
        try:
            if self.run.connection == "traci":
                _start_process(traci, cmd)
            else:
                with self._messages.capture():  # the warnings of loading the configuration
                    traci.start(cmd)
                traci = capturing(traci, self._messages)
        except Exception as err:  # noqa: BLE001 - libsumo raises TraCIException or FatalTraCIError
            self._messages.close()
            what = "sumo-gui to start and connect" if self.run.gui else "a configuration SUMO can load"
            said = "; ".join(self._messages.errors)  # SUMO's reason (an option this SUMO does not know, ...)
            raise ScenarioError(str(self.config), "", f"{what} ({' '.join(str(err).split())}"
                                + (f" SUMO: {said}" if said else "") + ")") from None
        SumoWorld._running, self._started = self, True
        self.traci = traci
        return traci

    def _close_simulation(self) -> None:
        """Close the running simulation and log what SUMO warned of (:class:`SumoMessages`)."""
        self._started = False
        try:
            self.traci.close()
        finally:
            if self._messages is not None:
                self._messages.close()
                self._messages = None

    def reset(self, seed: int) -> Observation:
        traci = self._start(seed)
        self._add_types()
        traci.route.add(EGO_ROUTE, list(self.route.edges))
        for _ in range(int(round(self.scenario.world.sumo_warmup / DT))):  # let the street fill up
            traci.simulation.step()
        self._add_occluders()
        self._add_ego()
        self._collided, self._arrived = False, False
        self._init_state(seed)
        self._place()
        traci.simulation.step()
        self._check_occluders()
        # the scene is the scenario's: the route file's own parked vehicles (shown by sumo-gui) go
        self._removed = {v for v in traci.vehicle.getIDList() if traci.vehicle.getTypeID(v) == "parked"}
        for veh in self._removed:
            traci.vehicle.remove(veh)
        traci.vehicle.setSpeedMode(EGO, 0)
        traci.vehicle.setLaneChangeMode(EGO, 0)
        self.t = 0.0
        self.contact_speed: float | None = None
        self._last_pose, self._last_bodies = self._pose(), self.road_user_bodies()
        return self._observe()

    def _place(self) -> None:
        """Impose the ego's and the occluders' poses (front bumpers, SUMO angles).  Once the ego's
        front has passed its route's end (road x beyond ``route.x_range``) it leaves SUMO, as a
        SUMO vehicle arrives: the world goes on integrating it, SUMO no longer has it."""
        tr, keep = self.traci, self.road.keep_route
        x, y, heading, speed = self._pose()
        if not self._arrived and x + EGO_LENGTH / 2.0 > self.route.x_range[1]:
            self._leave_sumo()
        if not self._arrived:
            fx, fy, angle = self.road.front(x, y, heading, EGO_LENGTH)
            tr.vehicle.moveToXY(EGO, "", 0, fx, fy, angle, keepRoute=keep)
            tr.vehicle.setSpeed(EGO, max(speed, 0.0))
        for vid, o in self._occluders:
            fx, fy, angle = self.road.front(o.x, o.y, o.heading, o.length)
            tr.vehicle.moveToXY(vid, "", 0, fx, fy, angle, keepRoute=keep)
            tr.vehicle.setSpeed(vid, 0.0)

    def _leave_sumo(self) -> None:
        """The ego has arrived at its route's end: SUMO no longer has it (as a SUMO vehicle arriving)."""
        self._arrived = True
        self.traci.vehicle.remove(EGO)
        log.info("the ego reached the end of its route at t = %.1f s and left SUMO", self.t)

    def step(self, action: Action) -> Observation:
        tr = self.traci
        self._advance(action)
        self._before_step()
        self._place()
        try:
            tr.simulation.step()
        except Exception as err:  # noqa: BLE001
            raise RuntimeError(f"SUMO failed at t = {self.t + DT:.1f} s: {err}") from None
        self._check_contact(any(c.collider == EGO or c.victim == EGO for c in tr.simulation.getCollisions()))
        self.t = round(self.t + DT, 10)
        return self._observe()

    # -- contact --------------------------------------------------------------------------------
    def _check_contact(self, reported: bool) -> None:
        """Latch the first contact (SUMO's report or our geometric check) and the ego's speed then."""
        pose, bodies = self._pose(), self.road_user_bodies()
        if not self._collided:
            frame = self._first_touching_frame(pose, bodies)
            if frame is not None or reported:
                f = 1.0 if frame is None else frame
                self._collided = True
                self.contact_speed = float(self._last_pose[3] + f * (pose[3] - self._last_pose[3]))
        self._last_pose, self._last_bodies = pose, bodies

    def _first_touching_frame(self, pose: tuple[float, float, float, float],
                              bodies: dict[str, np.ndarray]) -> float | None:
        """The first of the step's CONTACT_FRAMES frames (as a fraction of the step, in (0, 1]) at
        which the ego's body touches a road user's, None when it touches none.  Centres are
        interpolated linearly between the step's start and end; sizes and headings are the end's.
        A road user that moved sideways (across its end heading) by more than LANE_JUMP in the step
        changed lanes the way SUMO does by default, at once: it is where it was until the step's
        last frame and where it is at that frame, not swept across the lanes between."""
        if not bodies:
            return None
        ids = list(bodies)
        end = np.concatenate([bodies[i] for i in ids])  # (B, 5)
        start = np.concatenate([self._last_bodies.get(i, bodies[i]) for i in ids])
        moved = end[:, :2] - start[:, :2]
        jumped = np.abs(-moved[:, 0] * np.sin(end[:, 4]) + moved[:, 1] * np.cos(end[:, 4])) > LANE_JUMP
        (x0, y0, h0, _), (x1, y1, h1, _) = self._last_pose, pose
        for k in range(1, CONTACT_FRAMES + 1):
            f = k / CONTACT_FRAMES
            others = end.copy()
            others[:, :2] = start[:, :2] + f * moved
            if k < CONTACT_FRAMES:
                others[jumped, :2] = start[jumped, :2]
            ego = geometry.body_box(x0 + f * (x1 - x0), y0 + f * (y1 - y0), EGO_LENGTH, EGO_WIDTH, h0 + f * (h1 - h0))
            if geometry.boxes_touch(ego, others).any():
                return f
        return None

    def _centre_box(self, front: tuple[float, float], angle: float, length: float, width: float,
                    min_size: float = 0.0) -> np.ndarray:
        """A road-frame (1, 5) body box from SUMO's front position [m], angle [deg clockwise from
        north] and size [m] (vehicles and persons alike: SUMO places both by their front)."""
        cx, cy, heading = self.road.centre(front, angle, length)
        return geometry.body_box(cx, cy, length, width, heading, min_size)

    def person_body(self, pid: str) -> np.ndarray:
        """A SUMO person's body as a road-frame (1, 5) box, each side >= MIN_BODY_SIZE."""
        tr = self.traci
        return self._centre_box(tr.person.getPosition(pid), tr.person.getAngle(pid), tr.person.getLength(pid),
                                tr.person.getWidth(pid), geometry.MIN_BODY_SIZE)

    def road_user_bodies(self) -> dict[str, np.ndarray]:
        """Bodies of SUMO's persons and vehicles (not the ego) near it, as road-frame (1, 5) boxes."""
        tr = self.traci
        x, y, _, _ = self._pose()
        ex, ey, _ = self.road.to_sumo(x, y)
        near = lambda p: math.hypot(p[0] - ex, p[1] - ey) <= CONTACT_RADIUS  # noqa: E731
        out: dict[str, np.ndarray] = {}
        for pid in tr.person.getIDList():
            if near(tr.person.getPosition(pid)):
                out["person:" + pid] = self.person_body(pid)
        for vid in tr.vehicle.getIDList():
            front = tr.vehicle.getPosition(vid)
            if vid != EGO and near(front):
                out["vehicle:" + vid] = self._centre_box(front, tr.vehicle.getAngle(vid), tr.vehicle.getLength(vid),
                                                         tr.vehicle.getWidth(vid))
        return out

    # -- what a subclass gives ------------------------------------------------------------------
    @abstractmethod
    def _init_state(self, seed: int) -> None:
        """Set the ego's initial true state."""

    @abstractmethod
    def _advance(self, action: Action) -> None:
        """One 0.2 s step of the ego's true dynamics."""

    @abstractmethod
    def _pose(self) -> tuple[float, float, float, float]:
        """x, y, body heading [rad] and speed of the ego in the road frame."""

    def _before_step(self) -> None:
        """Called after the ego has moved, before SUMO steps (deliberately empty by default)."""

    @abstractmethod
    def _observe(self) -> Observation:
        """The world's sensor."""

    @abstractmethod
    def ground_truth(self) -> GroundTruth:
        """The true ego state and events (for the CSV and metrics)."""

    # -- the world's sensor ---------------------------------------------------------------------
    def occluder_boxes(self) -> np.ndarray:
        """Stopped and parked vehicles (not the ego) as oriented boxes in the road frame: (B, 5); in
        a route frame those whose front lies near the route (:meth:`RoadFrame.near`, ``NEAR_ROUTE``)."""
        tr = self.traci
        rows = [self._centre_box(tr.vehicle.getPosition(vid), tr.vehicle.getAngle(vid), tr.vehicle.getLength(vid),
                                 tr.vehicle.getWidth(vid))
                for vid in tr.vehicle.getIDList()
                if vid != EGO and vid not in self._removed and tr.vehicle.getSpeed(vid) <= 0.1
                and self.road.near(*tr.vehicle.getPosition(vid), NEAR_ROUTE)]
        return np.concatenate(rows) if rows else np.zeros((0, 5))

    def _contact_speed_or_nan(self) -> float:
        return NAN if self.contact_speed is None else self.contact_speed

    def version(self) -> str:
        import importlib.metadata

        return "SUMO " + importlib.metadata.version("eclipse-sumo")

    def close(self) -> None:
        if self._started:
            self._close_simulation()
        if SumoWorld._running is self:
            SumoWorld._running = None


class SumoOcclusionWorld(SumoRoadUsers, SumoWorld):
    """Scenario 1 on SUMO (``sumo_nets/occlusion``): the point-mass ego, occluders, pedestrians,
    all in the road frame (:class:`~aif_traffic.adapters.sumo_net.RoadFrame`; on a route off +x
    its lane frame: the ego's x, the sites' and the occluders' are s along the route, y is r).

    The sensor's line of sight to the sites and the pedestrians is blocked by the occluders (the
    stopped and parked vehicles SUMO has) and by the walls of the configuration's building
    polygons near the route (:func:`sumo_buildings.road_walls`, in the road frame; also given to
    the driver, ``Observation.walls``).  The route's traffic lights within ``SENSOR_RANGE`` ahead
    are seen (``Observation.stop_lines``: the stop line's road x and its state, 1 red, 0.5 amber,
    0 green; :mod:`aif_traffic.adapters.sumo_lights`); a step in which the ego's front crosses the
    line of a light that was red when the step began is logged as a warning and counted
    (:class:`~aif_traffic.adapters.sumo_lights.RedLightRuns`, as the traffic world counts it: the
    CSV's ``red_light``, the metric ``red_lights``).

    For the record (``<run>.road_users.csv`` and the sidecar's ``road``, drawn by ``aif-traffic
    animate``), the sensor also reads SUMO's road users in range and which of them are in line of
    sight (``Observation.road_users``; the occlusion driver does not use them)."""

    default_config = "sumo_nets/occlusion/occlusion.sumocfg"

    def __init__(self, scenario: Scenario, run: SumoRun | None = None):
        super().__init__(scenario, run)
        self.scenario = with_sites(scenario, self.setup)  # from_crossings: the driver's sites, the net's crossings
        self.sites = np.array([[p.x, p.y] for p in self.setup.sites], dtype=float).reshape(-1, 2)
        self.present = [p.present for p in self.setup.sites]
        self.walks = list(self.setup.walks)  # per site: how its person enters and crosses (sumo_sites.SiteWalk)
        self.walls = road_walls(building_walls(self.setup.files), self.road, self.route.x_range, NEAR_ROUTE)

    @classmethod
    def check(cls, scenario: Scenario) -> WorldCheck:
        """:meth:`SumoWorld.check`, and the building polygons of the additional files read."""
        setup = prepare(scenario, cls.default_config)
        building_walls(setup.files)
        return cls._checked(scenario, setup)

    def _init_state(self, seed: int) -> None:
        ego, route = self.scenario.ego, self.route
        self.state = {"x": route.start_x, "y": ego.y, "vx": route.start_speed, "vy": 0.0, "ax": 0.0, "ay": 0.0}
        self.peds: dict[int, str] = {}
        self._ped_last: dict[int, np.ndarray] = {}
        self._ped_body: dict[int, np.ndarray] = {}
        self._walked: dict[int, float] = {}  # per straight walker still walking: the distance it has walked [m]
        self._conflict = False
        self._ids, self._kinds, self._users = {}, {}, []  # SUMO's road users (SumoRoadUsers)
        self.red_lights = RedLightRuns()

    def _advance(self, action: Action) -> None:
        s = self.state
        lights = self._lights()
        x, vx, ax, y, vy, ay = step_point_mass(s["x"], s["vx"], s["y"], s["vy"], action.acceleration,
                                               action.lateral_acceleration, DT)
        if self._collided:
            vx = vy = ax = ay = 0.0
            x, y = s["x"], s["y"]
        if self.red_lights.step(lights, s["x"], float(x)):
            log.warning("the ego's front crossed a red light's stop line at t = %.1f s", self.t + DT)
        self.state = {"x": float(x), "y": float(y), "vx": float(vx), "vy": float(vy), "ax": float(ax), "ay": float(ay)}

    def _lights(self) -> list[tuple[float, float]]:
        """(road x of the stop line [m], state) of the route's traffic lights ahead of the ego's rear
        within SENSOR_RANGE (:func:`sumo_lights.light_states`)."""
        if not self.route.stop_lines:
            return []
        return light_states(self.traci, self.route.stop_lines, self.state["x"], SENSOR_RANGE)

    def _pose(self) -> tuple[float, float, float, float]:
        s = self.state
        return s["x"], s["y"], 0.0, math.hypot(s["vx"], s["vy"])  # a point mass does not yaw

    def _before_step(self) -> None:
        self._walk_straight()
        self._trigger_pedestrians()

    def _trigger_pedestrians(self) -> None:
        """A present pedestrian steps out when the ego comes within trigger distance: a SUMO person
        at the sidewalk point nearest its site, who walks over the crossing there (routed by
        SUMO) or, where there is none, straight across the road (:meth:`_walk_straight`)."""
        tr = self.traci
        trigger = self.scenario.world.pedestrian.trigger_distance
        for k, present in enumerate(self.present):
            if present and k not in self.peds and self.sites[k, 0] - self.state["x"] <= trigger:
                pid, walk = f"ped{k}", self.walks[k]
                tr.person.add(pid, walk.edge, walk.pos, depart=-3, typeID="walker")  # -3: now
                self.peds[k] = pid
                if walk.crossing:  # to the far sidewalk, where it stays (see pedestrian_positions)
                    tr.person.appendWalkingStage(pid, [walk.edge, walk.to_edge], arrivalPos=walk.arrival)
                else:  # it waits for SUMO; moveToXY walks it
                    tr.person.appendWaitingStage(pid, STRAIGHT_WAIT)
                    self._walked[k] = 0.0
                    self._move_person(k)

    def _move_person(self, k: int) -> None:
        """Put the straight walker of site k where its walk has taken it (SUMO frame, its heading)."""
        walk, d = self.walks[k], self._walked[k]
        h = walk.heading
        x, y = walk.start[0] + d * math.cos(h), walk.start[1] + d * math.sin(h)
        self.traci.person.moveToXY(self.peds[k], walk.edge, x, y, 90.0 - math.degrees(h), keepRoute=2)

    def _walk_straight(self) -> None:
        """Each straight walker one step (``world.pedestrian.speed`` x DT) along its walk; one step
        after it reached its end, on the far sidewalk, SUMO lets it go (it stays there, see
        pedestrian_positions)."""
        speed = self.scenario.world.pedestrian.speed
        for k in list(self._walked):
            if self._walked[k] >= self.walks[k].length:
                self.pedestrian_positions()  # its last position and body, before it goes
                self.traci.person.remove(self.peds[k])
                del self._walked[k]
                continue
            self._walked[k] = min(self._walked[k] + speed * DT, self.walks[k].length)
            self._move_person(k)

    def pedestrian_positions(self) -> dict[int, np.ndarray]:
        """Road-frame positions (SUMO's: the front) of the pedestrians that have stepped out, and
        their bodies (:meth:`pedestrian_bodies`).  SUMO removes a person when it arrives; it then
        stays where it arrived (on the far sidewalk)."""
        tr = self.traci
        alive = set(tr.person.getIDList())
        for k, pid in self.peds.items():
            if pid in alive:
                px, py = tr.person.getPosition(pid)
                self._ped_last[k] = np.array(self.road.from_sumo(px, py)[:2])
                self._ped_body[k] = self.person_body(pid)
        return dict(self._ped_last)

    def pedestrian_bodies(self) -> dict[int, np.ndarray]:
        """Per site whose pedestrian has stepped out, its last body as a road-frame (1, 5) box."""
        self.pedestrian_positions()
        return dict(self._ped_body)

    def ped_gap(self) -> float:
        """Shortest distance between the ego's body and the body of the nearest pedestrian still
        in its path [m] (0 in contact), NaN when there is none."""
        x, y, heading, _ = self._pose()
        ego = geometry.body_box(x, y, EGO_LENGTH, EGO_WIDTH, heading)
        peds = self.pedestrian_positions()
        gaps = [float(geometry.box_distance(ego, self._ped_body[k])[0, 0]) for k, p in peds.items()
                if self._in_path(k, p)]
        return min(gaps) if gaps else NAN

    def _in_path(self, k: int, pos: np.ndarray) -> bool:
        return not bool(geometry.pedestrian_cleared(self.sites[k, 1], pos[1], self.half_width,
                                                    self.scenario.world.pedestrian.clear_margin))

    def _observe(self) -> Observation:
        s = self.state
        eye = np.array([s["x"], s["y"]])
        boxes = self.occluder_boxes()
        peds = self.pedestrian_positions()
        d = self.scenario.preferences.conflict_reach  # from the ego's centre along x
        self._conflict = any(self._in_path(k, p) and abs(s["x"] - p[0]) < d for k, p in peds.items())
        site_visible = self._in_sight(eye, self.sites, boxes) if len(self.sites) else np.zeros(0, bool)
        observed, present, position = [], [], []
        for k in range(len(self.sites)):
            p = peds.get(k)
            ped_visible = p is not None and bool(self._in_sight(eye, p, boxes))
            observed.append(bool(site_visible[k]) or ped_visible)
            present.append(ped_visible)
            position.append(p if ped_visible else [NAN, NAN])
        speed = math.hypot(s["vx"], s["vy"])
        self._read_users()
        return Observation(
            t=self.t, x=s["x"], y=s["y"] + 0.0, heading=math.atan2(s["vy"], s["vx"]) + 0.0 if speed > 1e-9 else 0.0,
            speed=speed, vx=s["vx"], vy=s["vy"] + 0.0, ax=s["ax"], ay=s["ay"] + 0.0,
            ped_observed=np.array(observed, dtype=bool), ped_present=np.array(present, dtype=bool),
            ped_position=np.array(position, dtype=float).reshape(-1, 2), conflict=self._conflict,
            lane_exit=abs(s["y"]) > self.half_width, crossed_left=s["y"] > self.half_width,
            crossed_right=s["y"] < -self.half_width,
            road_users=tuple(self._road_user(u) for u in self.visible_users()),
            stop_lines=np.array(self._lights(), dtype=float).reshape(-1, 2), walls=self.walls,
        )

    def _in_sight(self, eye: np.ndarray, target: np.ndarray, boxes: np.ndarray) -> np.ndarray:
        """Line of sight from ``eye`` (2,) to ``target`` (..., 2) past the occluders ``boxes`` (B, 5)
        and the building walls (road frame) -> (...) bool."""
        seen = geometry.line_of_sight(eye, target, boxes)
        if self.walls.shape[0]:
            seen = seen & ~geometry.segments_cross_walls(eye, target, self.walls)
        return seen

    def lane_lines(self) -> list[dict]:
        """The net's lanes in the road frame, for drawing (:meth:`SumoRoadUsers.lane_lines`); in a
        route frame those whose every point lies near the route (:meth:`RoadFrame.near`,
        ``NEAR_ROUTE``), each point as its (s, r)."""
        lines = super().lane_lines()
        if self.road.route is None:
            return lines
        out = []
        for line in lines:
            if all(self.road.near(px, py, NEAR_ROUTE) for px, py in line["centre"]):
                centre = [[round(v, 3) + 0.0 for v in self.road.from_sumo(px, py)[:2]] for px, py in line["centre"]]
                out.append({"centre": centre, "width": line["width"]})
        return out

    @staticmethod
    def _road_user(u: SumoUser) -> RoadUser:
        """A SUMO road user as a record (road frame; ``ax`` NaN: not measured)."""
        x, y, length, width, heading = (float(v) for v in u.box[0])
        vx, vy = u.velocity
        return RoadUser(id=u.uid, kind=u.kind, x=x, y=y, heading=heading, vx=vx, vy=vy, ax=NAN, length=length,
                        width=width)

    def road_users_truth(self) -> tuple[RoadUser, ...]:
        """Every SUMO road user within SENSOR_RANGE of the ego's centre at this step, seen or not,
        as it truly is, sorted by id (those of ``Observation.road_users``)."""
        return tuple(sorted((self._road_user(u) for u in self._users), key=lambda u: u.id))

    def ground_truth(self) -> GroundTruth:
        s = self.state
        speed = math.hypot(s["vx"], s["vy"])
        return GroundTruth(
            x=s["x"], y=s["y"] + 0.0, heading=math.atan2(s["vy"], s["vx"]) + 0.0 if speed > 1e-9 else 0.0,
            speed=speed, vx=s["vx"], vy=s["vy"] + 0.0, ax=s["ax"], ay=s["ay"] + 0.0, conflict=bool(self._conflict),
            lane_exit=bool(abs(s["y"]) > self.half_width), ped_gap=self.ped_gap(), collision=bool(self._collided),
            contact_speed=self._contact_speed_or_nan(), red_light=self.red_lights.last)



class SumoGazeWorld(SumoWorld):
    """Scenario 2 on SUMO (``sumo_nets/timesharing``): the kinematic-bicycle ego with steering
    noise, and a sensor that masks position, heading and steering while the gaze is off the road."""

    default_config = "sumo_nets/timesharing/timesharing.sumocfg"

    def _init_state(self, seed: int) -> None:
        ego = self.scenario.ego
        self.rng = np.random.default_rng(seed)  # the world's steering disturbances
        self.noise = steering_noise_scale(self.scenario.world.steering_noise, DT)
        self.state = {"x": self.route.start_x, "y": ego.y, "theta": 0.0, "delta": 0.0, "v": self.route.start_speed,
                      "a": 0.0, "w": 0.0}
        self.gaze = 1
        self.dwell = SETTLED  # [s] the gaze's time on the road
        self.sensor_rng = np.random.default_rng([seed, 1])  # the glances' noise, apart from the disturbances

    def _advance(self, action: Action) -> None:
        s = self.state
        x, y, th, dl, v, a = step_bicycle(s["x"], s["y"], s["theta"], s["delta"], s["v"], action.acceleration,
                                          action.steering_rate, self.noise * self.rng.standard_normal(), DT)
        if self._collided:
            v, a = 0.0, 0.0
        self.state = {"x": float(x), "y": float(y), "theta": float(th), "delta": float(dl), "v": float(v),
                      "a": float(a), "w": float(action.steering_rate)}
        self.gaze = int(action.gaze)
        self.dwell = float(dwell_after(self.dwell, self.gaze, DT))

    def _pose(self) -> tuple[float, float, float, float]:
        s = self.state
        return s["x"], s["y"], s["theta"], s["v"]

    def _crossed(self) -> tuple[bool, bool]:
        y = self.state["y"]
        return y > self.half_width, y < -self.half_width

    def _observe(self) -> Observation:
        s = self.state
        on = self.gaze == 1
        left, right = self._crossed()
        seen = (lambda v: float(v) + 0.0) if on else (lambda v: NAN)
        y, theta, delta = s["y"], s["theta"], s["delta"]
        w = self.scenario.world
        if on and max(w.glance_noise) > 0.0:  # the glance's noise σ(τ) and no steering angle, as GazeLane-v0's
            noise = glance_noise(self.dwell, w.glance_noise, w.glance_acquisition) * self.sensor_rng.standard_normal(2)
            y, theta, delta = y + noise[0], theta + noise[1], NAN
        return Observation(
            t=self.t, x=seen(s["x"]), y=seen(y), heading=seen(theta), speed=s["v"],
            vx=seen(s["v"] * math.cos(s["theta"])), vy=seen(s["v"] * math.sin(s["theta"])), ax=s["a"], ay=NAN,
            steering=seen(delta), steering_rate=s["w"], gaze=self.gaze, lane_exit=left or right,
            crossed_left=left, crossed_right=right,
        )

    def ground_truth(self) -> GroundTruth:
        s = self.state
        left, right = self._crossed()
        return GroundTruth(
            x=s["x"], y=s["y"] + 0.0, heading=s["theta"] + 0.0, speed=s["v"], vx=s["v"] * math.cos(s["theta"]),
            vy=s["v"] * math.sin(s["theta"]) + 0.0, ax=s["a"], steering=s["delta"] + 0.0, steering_rate=s["w"] + 0.0,
            gaze=int(self.gaze), lane_exit=bool(left or right), collision=bool(self._collided),
            contact_speed=self._contact_speed_or_nan())


