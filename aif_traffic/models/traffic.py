"""The traffic generative model: the ego among other road users on a multi-lane road.

State per particle (columns):
    0-5            ego point mass [s, vs, as, r, vr, ar] (m, m/s, m/s^2) in its route's lane frame
                   (:mod:`aif_traffic.route`: s along the route, r to the left of its centre line;
                   on a straight road along x the frame is the road frame, s = x, r = y)
    6 + 14 u ...   road user slot u: [valid, id, x, y, vx, vy, ax, length, width, heading, curvature,
                   turn, bend_at, gives_way] in the road frame
    HIDDEN         not 0 where the particle holds a car hidden in each oncoming lane and on each
                   approach to the route (1 + which position on the approach's hidden stretch)
    SITES + 6 k    pedestrian site k: [present, crosses, x, y, vx, vy] (1/0, 1/0, m, m/s), road frame
The road users the driver sees are observed exactly (their slots are set from the observation); a
user that leaves sight keeps being predicted at its last velocity for ``MEMORY`` s, then its slot
is freed.  Every particle holds the same users; the particles differ only in the discrete
hypotheses (a hidden car; per site, a pedestrian and its intent), so the planner rolls out a
handful of distinct particles.

Hidden pedestrians (Scenario 1's sites on a street, ``world.pedestrian_sites``).  The driver knows
the sites and the parked occluders (as in the paper) and holds, per site not yet seen, three
hypotheses, stratified over the particles: no pedestrian (1 - p), a pedestrian that waits at the
kerb (p (1 - q)) and one that steps out and crosses now (p q), p = ``belief.p_pedestrian``, q =
``belief.p_crossing``.  A site in sight and empty rules out the first two, a pedestrian seen there
the first, a pedestrian seen walking the waiting one (:meth:`log_likelihood`: 0 or -inf).  The
intent is memoryless (documented choice): an unseen pedestrian stays at its site in the belief, and
at every decision "it crosses" means "it steps out now", so not having seen anyone step out so far
does not make a step-out less likely -- only seeing the site does.  A pedestrian seen standing keeps
both intents; one seen walking is predicted at its velocity.  A crossing pedestrian walks straight
across the road at ``world.pedestrian.speed``, away from its kerb; a waiting one stands.
A pedestrian is *in the ego's path* while it walks and has not yet cleared the far edge of the
ego's lane by ``world.pedestrian.clear_margin`` (the worlds' conflict rule), or while its body is
inside the lane: one waiting at the kerb is beside the path, not in it.
Two preferences: a *conflict* -- a pedestrian in the path within ``conflict_reach`` of the ego's
centre along the road, swept over a step (the worlds' conflict column) -- sized by the kinetic
energy the ego has in it, ``conflict · min(1, v²/(10 m/s)²) · (1 - κ τ/H)`` with *no floor*
(standing still beside a pedestrian's path is not dangerous: this is what lets the driver creep
into view of a site it can see only from inside the zone, where Scenario 1's safe driver, whose
pedestrian stands in its path at the kerb, waits for ever); and *contact* -- the ego's body,
swept over a step, touching the pedestrian's (``PEDESTRIAN_SIZE`` square) -- the graded collision
with the floor ``conflict_floor``, once per rollout.  Contingency policies branch on the site
hypotheses: the predicted observations are, per site, whether it is in line of sight from the
ego's centre past the known occluders and the pedestrian's position when one is seen there
(:meth:`site_observation`), and particles that have seen the same so far act alike.

Predictions (documented choice): each road user follows its lane as the driver sees it bend under
it -- an arc of the lane's curvature at the user's position (a straight line on a straight lane) --
at its speed, with its observed acceleration along the path until it stops (a braking leader is
predicted to stop, not to go on at its current speed) -- and a braking vehicle also keeping its
speed (:meth:`vehicles_may_go_on`: one crossing or oncoming, braking before the turn it
signals, may be slowing for its turn, not stopping -- unless the world says it gives way to the
ego there: ``RoadUser.gives_way``); a walking pedestrian (a body within
``PEDESTRIAN_EXTENT``) is predicted both walking on and standing where it is (it may stop in the
ego's path, as SUMO's persons on a crossing do: :meth:`pedestrians_may_stop`).  The ego's planned (s, r) paths are mapped
to the road frame through the route frame and met with the users there: each pair's gaps are
measured along and across the ego's heading, the user's body projected on those axes.

Preferences over each predicted step: speed N(v_pref, σ) (v_pref the road's speed limit unless
the scenario sets one), accelerations N(0, σ_a) on both axes, lane keeping as a triangle around
the *nearest* lane centre (any lane the road has) -- and, for a path that ends in the lane it
starts in (it keeps its lane), ``SWERVE`` · (excess / 0.1 m)² at each step farther than
``LANE_TOLERANCE`` from the centre: a driver keeping its lane does not edge around what is in it,
it brakes (a path to another lane is a lane change and pays the triangle only) --, the lateral
acceleration felt in a curve
(v² κ at the route's curvature κ, a zero-mean Gaussian of spread ``curve_acceleration_std``,
scored apart from the commanded lateral acceleration: only slowing down lowers it, drifting across
the lane does not),
``junction_dwell`` per step standing or crawling with the body in a conflict zone of the route
(where other roads' lanes cross or merge: it waits before a junction rather than in it), an absolute penalty
outside the road, a time
headway to the vehicle ahead in the ego's lane below ``time_headway`` penalised as
-½((h_min - h)/σ_h)², and a collision — the ego's body overlapping a road user's — as the safe
driver's graded conflict (:class:`GradedConflict`), scaled by the speed at which the two bodies
meet (their closing speed along the road), once per rollout.  Closer than a clearance to another body
(``CLEARANCE``: 1 m along and 0.4 m across, both gaps at once; a user crossing the ego's way, more
than 30° apart, is stretched along its motion by ``PASSING_TIME`` at its speed before and after it, so
a gap taken across its path leaves 0.3 s either side) costs ``INTRUSION`` · depth² at
every step, depth the share of the clearance intruded (1 when touching): a per-step cost, so that a
driver already too close to a car beside it always gains by moving away (an event once per
rollout would cost every plan the same once it has begun).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from aif_traffic import geometry
from aif_traffic.agent.model import ActionSpace, Rollout
from aif_traffic.agent.preferences import Absolute, Gaussian, GradedConflict, Triangular
from aif_traffic.compiled import use_compiled
from aif_traffic.kinematics import CRAB, step_car_mass, step_point_mass
from aif_traffic.models.hidden_traffic import POSITIONS, update_fronts
from aif_traffic.models.occlusion import PEDESTRIAN_SIZE, OcclusionModel
from aif_traffic.models.occlusion_kernel import box_constants
from aif_traffic.models.stop_lines import must_stop
from aif_traffic.models.traffic_kernel import ego_paths_lateral, pair_terms, phantom_paths, site_paths
from aif_traffic.records import LANE_AHEAD_STEP, Action, Observation, RoadUser
from aif_traffic.route import RouteFrame
from aif_traffic.scenario import DT, EGO_LENGTH, EGO_WIDTH, Scenario

EGO_COLUMNS = 6
X, VX, AX, Y, VY, AY = range(EGO_COLUMNS)
SLOT_COLUMNS = 14
VALID, ID, UX, UY, UVX, UVY, UAX, ULEN, UWID, UHD, UK, UTURN, UBEND, UYIELD = range(SLOT_COLUMNS)
SLOTS = 16  # road users tracked at once (the nearest)
HIDDEN = EGO_COLUMNS + SLOT_COLUMNS * SLOTS  # state column of the hidden-vehicle hypothesis
MEMORY = 2.0  # [s] a user out of sight is still predicted this long
LATERAL_MARGIN = 0.3  # [m] a vehicle this close to the ego's lane (bodies' sides) is in its lane for the headway
CLEARANCE = (1.0, 0.4)  # [m] (along, across): the gap between bodies the driver keeps
BRAKING_MARGIN = 1.5  # a road user seen braking is predicted to brake this much harder (it may be braking for what the ego cannot see)
ZONE_SPEED = 5.0  # [m/s] below this, time in a conflict zone counts as waiting in it ...
ZONE_SHARE = 0.8  # ... or below this share of the preferred speed where that is lower (a living street's 2.8 m/s)
ZONE_EASE = 0.5  # [m/s^2] ... unless it is pulling away through it (slowing down no more than this)
PASSING_TIME = 0.3  # [s] a crossing user's body is kept clear of this long before and after it passes
INTRUSION = 200.0  # [nats per step] at zero gap inside the clearance (a quadratic in the intrusion depth)
STOP_LINE_DEPTH = 1.0  # [m] along the route: the standing body a red stop line is to the driver
SITES = HIDDEN + 1  # first state column of the pedestrian sites
SITE_COLUMNS = 6
PRESENT, CROSSES, PX, PY, PVX, PVY = range(SITE_COLUMNS)
WALKING = 0.2  # [m/s] a pedestrian faster than this is walking: its intent to cross is seen
PEDESTRIAN_CONFLICT_SPEED = 10.0  # [m/s] a conflict or contact with a pedestrian at this speed costs the full penalty
LANE_TOLERANCE = 0.3  # [m] from its lane's centre a driver keeping its lane stays within (the ego's lane-keeping check allows 0.5 m)
ROUTE_LANE = 3.0  # [nats per step] in another lane than the one the route leaves the road by (SUMO: where it has several)
SWERVE = 3.0  # [nats per step] at 0.1 m beyond LANE_TOLERANCE while keeping lane (a quadratic in the excess)
CENTRE_DEADBAND = 0.1  # [m], [m/s] closer to the lane centre and slower across it the ego is settled (no return planned)
CENTRE_OMEGA = 1.5  # [rad/s] of the candidate plans' return to the lane centre (settled in about 3 s)
PEDESTRIAN_EXTENT = 1.0  # [m] a road user's body no longer and no wider than this is a pedestrian's to the driver
FOLLOWER_DECEL = 4.5  # [m/s^2] SUMO's drivers' default deceleration: a follower that can stop for the ego at this does
FOLLOW_GAP = 2.5  # [m] ... this far behind it (SUMO's default minGap)
CREEP_SPEED = 1.5  # [m/s] of the candidate plans that edge forward into view of a site


@dataclass(frozen=True)
class TrafficPreferences:
    speed: Gaussian
    acceleration: Gaussian
    road_exit: Absolute
    collision: GradedConflict
    pedestrian_conflict: GradedConflict  # a pedestrian in the path within the reach: no floor
    pedestrian_contact: GradedConflict  # touching a pedestrian: floored


class TrafficModel:
    """The driver's model of traffic on a straight multi-lane road (see the module docstring)."""

    deterministic = True
    dt = DT

    def __init__(self, scenario: Scenario):
        pref, pl, w = scenario.preferences, scenario.planner, scenario.world
        self.scenario = scenario
        self.lane_width = w.lane_width
        self.lanes = np.array([[0.0, 1.0]])  # (L, 2) centre r, direction; replaced by the observed road
        self.frame = RouteFrame.straight()  # the ego's lane frame; replaced by the observed route
        self.route_lane = float("nan")  # [m] centre r of the lane the route leaves the road by (NaN: any)
        self.lanes_end = float("nan")  # [m] s where the lanes seen end (the junction ahead; NaN: unknown)
        self.stopping = False  # a red (or amber) stop line ahead stands in the way this step
        self.road_end = float("nan")  # [m] s where the road ends (the route's end on SUMO; NaN: none)
        # the ego's kinematics as the world's: on SUMO a car's (no sideways slide standing), on highway-env a point mass
        self.crab: float | None = CRAB if w.backend == "sumo" else None
        self.pull_away = w.backend == "sumo"  # pulling away through a conflict zone is not dwelling (users' SUMO nets)
        self.followers_stop = w.backend == "sumo"  # SUMO's drivers behind the ego brake for it (followers_braking)
        self.exact_bodies = w.backend == "sumo"  # bodies meet and lead on the user's axes too (_pair_terms)
        self.lane_ahead: np.ndarray | None = None  # (L, K+1) the lanes' centres ahead (None: parallel), from s = lanes_at
        self.lanes_at = 0.0
        self.time_headway, self.headway_std = pref.time_headway, pref.headway_std
        self.curve_std = pref.curve_acceleration_std
        self.junction_dwell = pref.junction_dwell
        self.zones = np.zeros((0, 2))  # (Z, 2) [s_in, s_out] of the route's conflict zones (observed)
        self.speed_from_road = pref.speed_from_road
        self.preferences = TrafficPreferences(
            speed=Gaussian(pref.speed.mean, pref.speed.std),
            acceleration=Gaussian(pref.acceleration.mean, pref.acceleration.std),
            road_exit=Absolute(pref.lane_exit),
            collision=GradedConflict(pref.conflict, pref.conflict_floor, pref.conflict_speed, pref.conflict_lateness),
            pedestrian_conflict=GradedConflict(pref.conflict, 0.0, PEDESTRIAN_CONFLICT_SPEED, pref.conflict_lateness),
            pedestrian_contact=GradedConflict(pref.conflict, pref.conflict_floor, PEDESTRIAN_CONFLICT_SPEED,
                                              pref.conflict_lateness),
        )
        self.action_space = ActionSpace(
            names=("acceleration", "lateral_acceleration"),
            low=(pl.acceleration_bounds[0], pl.lateral_acceleration_bounds[0]),
            high=(pl.acceleration_bounds[1], pl.lateral_acceleration_bounds[1]),
            init_std=(pl.init_std, pl.lateral_init_std),
            categories=(0, 0),
        )
        self.ego_start = scenario.ego
        self.p_hidden = scenario.belief.p_hidden_vehicle
        self.sites = np.array([[k.x, k.y] for k in w.pedestrian_sites], dtype=float).reshape(-1, 2)  # (K, 2) [m]
        self.n_sites = self.sites.shape[0]
        self.p_pedestrian, self.p_crossing = scenario.belief.p_pedestrian, scenario.belief.p_crossing
        self.walk_speed, self.clear_margin = w.pedestrian.speed, w.pedestrian.clear_margin
        self.reach = pref.conflict_reach
        self.boxes = geometry.boxes_array([o.box() for o in w.occluders])  # (B, 5) the parked occluders it knows
        self._box_frame = box_constants(self.boxes, EGO_LENGTH, EGO_WIDTH)[0]
        self.compiled = use_compiled(pl.compiled)
        self.null = pl.kde_null
        self.fronts: np.ndarray | None = None  # (A,) [m] per approach to the route, known empty below (hidden_traffic)
        self.walls = np.zeros((0, 4))  # (W, 4) the walls near the ego that block sight (Observation.walls), this step's
        self._epoch = 0  # observations taken in (condition): what the cached user paths were made under
        self._paths_key: tuple | None = None  # (epoch, horizon, particles) of the cached user_paths
        self._paths: tuple = ()

    @property
    def state_dim(self) -> int:
        return SITES + SITE_COLUMNS * self.n_sites  # HIDDEN: a car hidden in each oncoming lane (1) or not

    # -- belief ---------------------------------------------------------------------------------
    def initial_particles(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """The ego at its start; the hidden-vehicle hypothesis stratified so that round(n p) particles
        hold one (p = ``belief.p_hidden_vehicle``)."""
        self.fronts = None  # a new episode: nothing known of the approaches yet
        self._epoch += 1
        p = np.zeros((n, self.state_dim))
        p[:, X], p[:, VX], p[:, Y] = self.ego_start.x, self.ego_start.speed, self.ego_start.y
        strata = (rng.random() + np.arange(n)) / n
        p[:, HIDDEN] = rng.permutation(strata < self.p_hidden).astype(float)
        site = self._site_view(p)
        for k in range(self.n_sites):  # none / waits / crosses, stratified jointly
            u = rng.permutation((rng.random() + np.arange(n)) / n)
            site[:, k, PRESENT] = u < self.p_pedestrian
            site[:, k, CROSSES] = u < self.p_pedestrian * self.p_crossing
            site[:, k, PX], site[:, k, PY] = self.sites[k]
        return p

    def _site_view(self, particles: np.ndarray) -> np.ndarray:
        """(N, K, SITE_COLUMNS) view of the pedestrian-site columns."""
        return particles[:, SITES:].reshape(particles.shape[0], self.n_sites, SITE_COLUMNS)

    def _slots(self, particles: np.ndarray) -> np.ndarray:
        """(N, SLOTS, SLOT_COLUMNS) view of the road-user slots."""
        return particles[:, EGO_COLUMNS:HIDDEN].reshape(particles.shape[0], SLOTS, SLOT_COLUMNS)

    def _step_ego(self, x, vx, y, vy, ax, ay):
        """One step of the ego as the world moves it: :func:`kinematics.step_car_mass` on SUMO (the
        SUMO traffic world's), :func:`kinematics.step_point_mass` on highway-env (TrafficEgo's)."""
        if self.crab is None:
            return step_point_mass(x, vx, y, vy, ax, ay, self.dt)
        return step_car_mass(x, vx, y, vy, ax, ay, self.dt, self.crab)

    def propagate(self, particles: np.ndarray, action: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """The ego by its point mass, each road user one step along its prediction; a slot not
        refreshed by an observation ages (column VALID counts down from MEMORY in seconds)."""
        out = particles.copy()
        x, vx, ax, y, vy, ay = self._step_ego(particles[:, X], particles[:, VX], particles[:, Y], particles[:, VY],
                                              action[0], action[1])
        out[:, X], out[:, VX], out[:, AX], out[:, Y], out[:, VY], out[:, AY] = x, vx, ax, y, vy, ay
        s = self._slots(out)
        ux, uy, uvx, uvy, uh = self.predict(s[..., UX], s[..., UY], s[..., UVX], s[..., UVY], s[..., UAX],
                                            s[..., UHD], s[..., UK], 1, s[..., UTURN], s[..., UBEND])
        s[..., UTURN] = np.maximum(s[..., UTURN] - np.abs(uh[..., 0] - s[..., UHD]), 0.0)  # what is left of its bend
        s[..., UBEND] = np.maximum(s[..., UBEND] - np.hypot(ux[..., 0] - s[..., UX], uy[..., 0] - s[..., UY]), 0.0)
        s[..., UX], s[..., UY], s[..., UVX], s[..., UVY], s[..., UHD] = (ux[..., 0], uy[..., 0], uvx[..., 0],
                                                                         uvy[..., 0], uh[..., 0])
        s[..., VALID] = np.maximum(s[..., VALID] - self.dt, 0.0)
        s[..., UYIELD] = 0.0  # giving way is what the world says of a user seen now (condition sets it again)
        site = self._site_view(out)  # a seen pedestrian walks on; an unseen one stays at its site
        site[..., PX] += site[..., PVX] * self.dt
        site[..., PY] += site[..., PVY] * self.dt
        return out

    def condition(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """The ego's kinematics (in its route's lane frame where the world gives one) and every road
        user in sight are observed exactly."""
        self._epoch += 1
        out = particles.copy()
        if obs.route is not None and obs.frame_pose is not None:
            self.frame = obs.route
            self.zones = np.asarray(obs.conflict_zones, dtype=float).reshape(-1, 2)
            f = obs.frame_pose
            out[:, :EGO_COLUMNS] = [f.s, f.vs, f.as_, f.r, f.vr, f.ar]
        else:
            self.frame = RouteFrame.straight()
            self.zones = np.zeros((0, 2))
            out[:, :EGO_COLUMNS] = [obs.x, obs.vx, obs.ax, obs.y, obs.vy, obs.ay]
        if obs.lanes.shape[0]:
            self.lanes = np.asarray(obs.lanes, dtype=float)
        self.route_lane, self.lanes_end, self.road_end = float(obs.route_lane), float(obs.lanes_end), float(obs.road_end)
        ahead = np.asarray(obs.lane_ahead, dtype=float)
        self.lane_ahead = ahead if ahead.ndim == 2 and ahead.shape[0] == self.lanes.shape[0] and ahead.size else None
        self.lanes_at = float(out[0, X])  # [m] the s the lanes were seen at
        if np.isfinite(obs.lane_width):
            self.lane_width = float(obs.lane_width)
        if self.speed_from_road and np.isfinite(obs.speed_limit) and obs.speed_limit != self.preferences.speed.mean:
            self.set_preferred_speed(float(obs.speed_limit))
        s = self._slots(out)
        ids = s[0, :, ID]
        live = s[0, :, VALID] > 0.0
        at_sites = self.site_pedestrians(obs)
        site = self._site_view(out)
        for k, u in at_sites.items():  # the pedestrian seen at a site: exactly, in the site's columns
            site[:, k, PX], site[:, k, PY], site[:, k, PVX], site[:, k, PVY] = u.x, u.y, u.vx, u.vy
        taken_ids = {u.id for u in at_sites.values()}
        others = [u for u in obs.road_users if u.id not in taken_ids]
        seen = sorted(others, key=lambda u: (u.x - obs.x) ** 2 + (u.y - obs.y) ** 2)[:SLOTS]
        taken = np.zeros(SLOTS, dtype=bool)
        for u in seen:
            match = np.flatnonzero(live & (ids == u.id) & ~taken)
            if match.size:
                k = match[0]
            else:  # a free slot, else the stalest one not taken this step
                free = np.flatnonzero(~live & ~taken)
                k = free[0] if free.size else int(np.argmin(np.where(taken, np.inf, s[0, :, VALID])))
            s[:, k] = [MEMORY, u.id, u.x, u.y, u.vx, u.vy, u.ax, u.length, u.width, u.heading, u.curvature, u.turn,
                       u.bend_at, float(u.gives_way)]
            taken[k] = True
            live[k] = True
        self._place_stop_lines(out, obs)
        self._place_phantoms(out, obs)
        self._place_cross_traffic(out, obs)
        return out

    def _place_stop_lines(self, particles: np.ndarray, obs: Observation) -> None:
        """A red stop line ahead (``obs.stop_lines``: [s, state] along the route) is a standing body
        just beyond the line, across the lane, for this step (it ages out at the next, as the
        hidden-car hypothesis does); an amber one only while the ego can still stop before it at
        half the braking bound, and a red one the ego cannot stop before even at the bound is
        passed (it is committed).  The body spans the ego's carriageway: every lane of its direction
        at the ego (``self.lanes``) and a lane's width beyond the outer ones (at least a lane's width
        each side of the route), so that changing lanes does not lead past a red line or the route's
        end.  Written into a free slot, else the farthest road user's."""
        self.stopping = False
        if obs.frame_pose is None or not obs.stop_lines.shape[0]:
            return
        f, brake = obs.frame_pose, -self.action_space.low[0]
        own = np.concatenate([[0.0], self.lanes[self.lanes[:, 1] > 0, 0]])
        lo, hi = float(own.min()) - self.lane_width, float(own.max()) + self.lane_width
        s = self._slots(particles)
        for k, (line, state) in enumerate(np.asarray(obs.stop_lines, dtype=float)):
            room = line - (f.s + EGO_LENGTH / 2.0)
            if not must_stop(room, f.vs, state, brake):
                continue
            x, y, h = self.frame.to_world(line + STOP_LINE_DEPTH / 2.0, 0.5 * (lo + hi))
            free = np.flatnonzero(s[0, :, VALID] <= 0.0)
            far = np.where(s[0, :, ID] <= -100.0, -np.inf, np.hypot(s[0, :, UX] - obs.x, s[0, :, UY] - obs.y))
            slot = free[0] if free.size else int(np.argmax(far))
            s[:, slot] = [self.dt, -(100.0 + k), x, y, 0.0, 0.0, 0.0, STOP_LINE_DEPTH, hi - lo, h, 0.0, np.inf, 0.0, 0.0]
            ahead = self.zones[self.zones[:, 1] > f.s + EGO_LENGTH / 2.0] if self.zones.shape[0] else self.zones
            self.stopping |= bool(ahead.shape[0] and line <= ahead[:, 1].min())  # in the way through the next zone

    def _place_phantoms(self, particles: np.ndarray, obs: Observation) -> None:
        """The hypothesis of a car hidden in each oncoming lane, held by the particles whose HIDDEN
        column is 1 (prior ``belief.p_hidden_vehicle``): it stands just beyond what the driver can
        see of that lane (``obs.lane_visibility``) and comes at the speed limit.  The driver cannot
        rule one out, so pulling out where one could hide (behind a truck on a two-way road) costs
        that probability of a head-on collision.  Written into a free slot with id -(1 + lane) for
        this step only (it ages out at the next); the particles without the hypothesis leave it free."""
        if obs.lane_visibility.shape[0] != obs.lanes.shape[0]:
            return
        held = particles[:, HIDDEN] > 0.5
        if not held.any():
            return
        sub = particles[held]
        s = self._slots(sub)
        limit = obs.speed_limit if np.isfinite(obs.speed_limit) else self.preferences.speed.mean
        for k, ((centre, direction), seen) in enumerate(zip(obs.lanes, obs.lane_visibility)):
            if direction > 0:
                continue
            phantom_id = -(1.0 + k)
            slot = np.flatnonzero(s[0, :, ID] == phantom_id)
            if not slot.size:
                slot = np.flatnonzero(s[0, :, VALID] <= 0.0)
            if not slot.size:
                continue
            s[:, slot[0]] = [self.dt, phantom_id, obs.x + seen + EGO_LENGTH, centre, -limit, 0.0, 0.0, EGO_LENGTH,
                             EGO_WIDTH, np.pi, 0.0, np.inf, 0.0, 0.0]
        particles[held] = sub

    def _place_cross_traffic(self, particles: np.ndarray, obs: Observation) -> None:
        """The hypothesis of a car hidden on each approach to the route (a crossing lane, a
        roundabout's ring: :mod:`models.hidden_traffic`), held by the particles whose HIDDEN column
        is not 0, as the oncoming one is.  Where on the hidden stretch it is, is a hypothesis too:
        at the first observation of a route with approaches the particles holding a hidden car are
        dealt round the ``POSITIONS`` (HIDDEN = 1 + k, in particle order), and those with HIDDEN = 1
        + k hold it at position k.  Written into free slots with ids -(200 + j) for this step only."""
        self.walls = obs.walls
        if not obs.approaches or len(obs.approach_visible) != len(obs.approaches):
            self.fronts = None
            return
        seen = np.array([[u.x, u.y, u.length, u.width, u.heading] for u in obs.road_users], dtype=float).reshape(-1, 5)
        limit = obs.speed_limit if np.isfinite(obs.speed_limit) else self.preferences.speed.mean
        open_ = obs.approach_open if obs.approach_open.shape[0] == len(obs.approaches) else None
        self.fronts, cars = update_fronts(self.fronts, obs.approaches, obs.approach_visible, seen, self.dt, limit, open_)
        held = np.flatnonzero(particles[:, HIDDEN] > 0.5)
        if held.size and np.all(particles[held, HIDDEN] == 1.0):  # not yet dealt round the positions
            particles[held, HIDDEN] = 1.0 + np.arange(held.size) % POSITIONS
        for k in range(POSITIONS):
            rows = cars[cars[:, 5] == k]
            group = particles[:, HIDDEN] == 1.0 + k
            if not rows.shape[0] or not group.any():
                continue
            sub = particles[group]
            s = self._slots(sub)
            for j, (x, y, h, v, kappa, _) in enumerate(rows):
                slot = np.flatnonzero(s[0, :, VALID] <= 0.0)
                if not slot.size:
                    break
                s[:, slot[0]] = [self.dt, -(200.0 + j), x, y, v * np.cos(h), v * np.sin(h), 0.0, EGO_LENGTH, EGO_WIDTH,
                                 h, kappa, np.inf, 0.0, 0.0]
            particles[group] = sub

    def site_pedestrians(self, obs: Observation) -> dict[int, RoadUser]:
        """The pedestrian road user seen at each site the world reports one at (``ped_present``,
        at ``ped_position``), by site index."""
        out: dict[int, RoadUser] = {}
        if not self.n_sites or obs.ped_present.shape[0] != self.n_sites:
            return out
        walkers = [u for u in obs.road_users if u.kind == "pedestrian"]
        for k in np.flatnonzero(obs.ped_present & obs.ped_observed):
            px, py = obs.ped_position[k]
            near = [u for u in walkers if abs(u.x - px) < 1e-6 and abs(u.y - py) < 1e-6]
            if near:
                out[int(k)] = near[0]
        return out

    def log_likelihood(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """0 for particles whose site hypotheses agree with every site in sight, -inf otherwise: a
        site in sight has a pedestrian exactly where one is seen, and one seen walking does not
        wait.  (N,)."""
        ok = np.ones(particles.shape[0], dtype=bool)
        if not self.n_sites or obs.ped_observed.shape[0] != self.n_sites:
            return np.zeros(particles.shape[0])
        site = self._site_view(particles)
        walking = self.site_pedestrians(obs)
        for k in np.flatnonzero(obs.ped_observed):
            ok &= (site[:, k, PRESENT] > 0.5) == bool(obs.ped_present[k])
            u = walking.get(int(k))
            if u is not None and np.hypot(u.vx, u.vy) > WALKING:
                ok &= site[:, k, CROSSES] > 0.5
        return np.where(ok, 0.0, -np.inf)

    def recover(self, particles: np.ndarray, obs: Observation) -> np.ndarray:
        """The particles conditioned on the observation, their site hypotheses set to what is seen
        (a site in sight: a pedestrian or not; one seen walking: it crosses; one seen standing where
        no particle held a pedestrian keeps the particles' intent column, 0: it waits)."""
        out = self.condition(particles, obs)
        if self.n_sites and obs.ped_observed.shape[0] == self.n_sites:
            site = self._site_view(out)
            walking = self.site_pedestrians(obs)
            for k in np.flatnonzero(obs.ped_observed):
                site[:, k, PRESENT] = float(obs.ped_present[k])
                u = walking.get(int(k))
                if u is not None and np.hypot(u.vx, u.vy) > WALKING:
                    site[:, k, CROSSES] = 1.0
        return out

    def summary(self, particles: np.ndarray, weights: np.ndarray) -> dict[str, float]:
        y = particles[:, Y]
        out = {"y_std": 0.0, "y_mean": float(weights @ y), "road_users": float(np.sum(self._slots(particles)[0, :, VALID] > 0))}
        if self.n_sites:
            present = self._site_view(particles)[..., PRESENT]
            probs = [min(1.0, max(0.0, float(weights @ present[:, k]))) for k in range(self.n_sites)]
            out.update({f"p_pedestrian_{k}": q for k, q in enumerate(probs)})
            out["p_pedestrian"] = max(probs)
        return out

    def hypotheses(self, particles: np.ndarray) -> np.ndarray:
        """The discrete hypotheses the particles stand for, for contingency policies: (P, 2K + 1)
        per site [present, crosses] and the hidden car; without sites (P, 1) the hidden car when
        some particles hold one this step and others do not (the driver may yet see whether it is
        there: :meth:`phantom_sight`), else (P, 0) -- nothing to branch on: plan open loop."""
        if not self.n_sites:
            if not self._phantom_slots(particles).any() or np.all(particles[:, HIDDEN] == particles[0, HIDDEN]):
                return np.zeros((particles.shape[0], 0))
            return particles[:, [HIDDEN]]
        site = self._site_view(particles)
        return np.concatenate([site[..., [PRESENT, CROSSES]].reshape(particles.shape[0], -1), particles[:, [HIDDEN]]],
                              axis=1)

    def _phantom_slots(self, particles: np.ndarray) -> np.ndarray:
        """(S,) the slots holding a hidden car of the particles with the hypothesis: an oncoming one
        (ids -1 ... -99) or one on an approach (ids -200 ...), never a stop line."""
        s = self._slots(particles)
        ids, valid = s[..., ID], s[..., VALID] > 0.0
        return np.any(valid & (ids < 0.0) & ((ids > -100.0) | (ids <= -200.0)), axis=0)

    def phantom_sight(self, slots: np.ndarray, ux, uy, uh, valid):
        """What the driver would see of the hidden cars along a rollout: the hidden-car slots among
        the live ``slots`` (P, S, C) and their predictions ux, uy, uh (P, S, H) -> None without one,
        else (targets (J, H, 2) [m] where each would be, holds (P, J) which particles have it, boxes
        (H, S', 5) the bodies of the road users every particle holds -- the seen ones, which hide
        it), for :meth:`phantom_observation`."""
        ids = slots[..., ID]
        hidden = np.any(valid & (ids < 0.0) & ((ids > -100.0) | (ids <= -200.0)), axis=0)
        if not hidden.any():
            return None
        js = np.flatnonzero(hidden)
        holder = np.argmax(valid[:, js], axis=0)  # (J,) a particle that holds each
        targets = np.stack([ux[holder, js], uy[holder, js]], axis=-1)  # (J, H, 2)
        shared = np.flatnonzero(np.all(valid, axis=0) & (ids[0] >= 0.0))
        lw = np.broadcast_to(slots[0, shared][:, None, [ULEN, UWID]], (shared.size, ux.shape[-1], 2))
        boxes = np.concatenate([ux[0, shared][..., None], uy[0, shared][..., None], lw, uh[0, shared][..., None]],
                               axis=-1).transpose(1, 0, 2)  # (H, S', 5)
        return targets, valid[:, js], boxes

    def phantom_observation(self, x: np.ndarray, y: np.ndarray, sight, t: int) -> np.ndarray:
        """What the ego sees of the hidden cars from road-frame positions x, y (M, P) after step t:
        (M, P, 3J), per hidden car [in sight, its x, y when a particle holding it sees it, else the
        null placeholder] -- as :meth:`site_observation` for the sites.  In sight: the line from the
        ego's centre to where the car would be misses the seen road users' bodies at that step and the
        walls the driver knows (``Observation.walls``: buildings)."""
        targets, holds, boxes = sight
        eye = np.stack([x, y], axis=-1)[..., None, :]  # (M, P, 1, 2)
        visible = geometry.line_of_sight(eye, targets[None, None, :, t], boxes[t])  # (M, P, J)
        if self.walls.shape[0]:  # the walls within the box round the eyes and the targets (the others cross no sight line)
            px, py = np.concatenate([np.ravel(x), targets[:, t, 0]]), np.concatenate([np.ravel(y), targets[:, t, 1]])
            w = self.walls
            near = ((np.maximum(w[:, 0], w[:, 2]) >= px.min()) & (np.minimum(w[:, 0], w[:, 2]) <= px.max())
                    & (np.maximum(w[:, 1], w[:, 3]) >= py.min()) & (np.minimum(w[:, 1], w[:, 3]) <= py.max()))
            if near.any():
                visible &= ~geometry.segments_cross_walls(eye, targets[None, None, :, t], w[near])
        seen = visible & holds[None]
        per = np.stack([visible.astype(float), np.where(seen, targets[None, None, :, t, 0], self.null),
                        np.where(seen, targets[None, None, :, t, 1], self.null)], axis=-1)  # (M, P, J, 3)
        return per.reshape(per.shape[0], per.shape[1], -1)

    def to_action(self, action: np.ndarray) -> Action:
        return Action(acceleration=float(action[0]), lateral_acceleration=float(action[1]))

    # -- predictions ----------------------------------------------------------------------------
    def predict(self, x, y, vx, vy, ax, heading, curvature, steps: int, turn=None, bend_at=None):
        """Road users ``steps`` steps ahead: arrays (...) -> (..., steps) of x, y, vx, vy, heading.

        Along an arc of the given curvature [1/m] (a straight line at 0) from the direction of the
        velocity (of ``heading`` when standing), the acceleration ``ax`` applied along the path until
        the user stops; with ``turn`` (...) [rad] (how far its lane still turns; inf: no end), the
        arc ends once it has turned that far and the path goes on straight; with ``bend_at`` (...)
        [m] the arc begins only that far ahead (straight on before it: a car signalling its turn
        at the junction ahead)."""
        t = self.dt * np.arange(1, steps + 1)
        speed0 = np.hypot(vx, vy)
        moving = speed0 > 1e-6
        theta0 = np.where(moving, np.arctan2(vy, vx), heading)[..., None]
        cos = np.where(moving, vx / np.maximum(speed0, 1e-6), np.cos(heading))[..., None]
        sin = np.where(moving, vy / np.maximum(speed0, 1e-6), np.sin(heading))[..., None]
        speed, a, k = speed0[..., None], ax[..., None], curvature[..., None]
        stop = np.where(a < 0.0, speed / np.maximum(-a, 1e-9), np.inf)  # [s] until it stands
        tt = np.minimum(t, stop)
        dist = speed * tt + 0.5 * a * tt * tt
        v = np.maximum(speed + a * tt, 0.0)
        if not np.any(k):  # straight lanes only: the line itself
            return (x[..., None] + cos * dist, y[..., None] + sin * dist, cos * v, sin * v,
                    np.broadcast_to(theta0, dist.shape).copy())
        before = 0.0
        if bend_at is not None and np.any(bend_at):  # straight on up to the bend
            before = np.minimum(dist, np.asarray(bend_at, dtype=float)[..., None])
            dist = dist - before
        straight = 0.0
        if turn is not None and np.any(np.isfinite(turn)):  # the bend ends: an arc, then a straight line
            limit = np.asarray(turn, dtype=float)[..., None]
            arc = np.where(np.abs(k) * dist > limit, limit / np.maximum(np.abs(k), 1e-12), dist)
            straight, dist = dist - arc, arc
        turn = k * dist  # [rad] heading change along the arc
        theta = theta0 + turn
        small = np.abs(turn) < 1e-4  # a straight lane: the line itself (second order in the turn)
        k_safe = np.where(small, 1.0, k)
        dx = np.where(small, cos * dist - 0.5 * turn * dist * sin, (np.sin(theta) - sin) / k_safe)
        dy = np.where(small, sin * dist + 0.5 * turn * dist * cos, (cos - np.cos(theta)) / k_safe)
        c, s = np.where(small, cos, np.cos(theta)), np.where(small, sin, np.sin(theta))
        dx, dy = dx + straight * c + before * cos, dy + straight * s + before * sin
        return x[..., None] + dx, y[..., None] + dy, c * v, s * v, np.where(moving[..., None], theta, heading[..., None])

    # -- rollouts -------------------------------------------------------------------------------
    def rollout(self, particles: np.ndarray, plans: np.ndarray, rng: np.random.Generator) -> Rollout:
        """particles (P, D); plans (M, H, 2) open loop, or (M, B, H, 2) contingency policies
        (particle p follows branch min(p, B - 1) once it has seen something the lower ones have not;
        before that its group's branch: :meth:`branched_paths`) -> log preferences (M, P, H).

        What is in sight is seen exactly, so open loop without pedestrian sites there is no
        epistemic value; with sites the rollout gives the predicted site observations (M, P, H, 3K)
        for the agent's entropy.  Contingency policies also predict what the driver would see of the
        hidden cars (:meth:`phantom_observation`): the rollout gives the observations, the groups
        and the branches as applied, so seeing whether a car is there counts as information, and a
        branch can act on it."""
        contingent = plans.ndim == 4
        m, h = plans.shape[0], plans.shape[-2]
        peds, s, valid, preds, sight = self.user_paths(particles, h, contingent)
        obs = groups = applied = None
        if contingent:  # (M, P, H): each particle drives its own branch
            branch_of = np.minimum(np.arange(particles.shape[0]), plans.shape[1] - 1)
            ss, vss, ass, rs, vrs, applied, obs, groups = self.branched_paths(particles, plans, branch_of, peds, sight)
            lateral = applied[..., 1]
        else:
            ss, vss, ass, rs, vrs = self.ego_paths(particles[0], plans)  # (M, 1, H) in the lane frame: every particle holds the same ego
            lateral = plans[:, None, :, 1]
        pref = self.preferences
        speed = vss  # progress along the route (a sideways drift while standing is no speed gained)
        centripetal = vss * vss * self.frame.curvature_at(ss)  # [m/s^2] felt in a curve (0 on a straight road)
        log_pref = (pref.speed.log_prob(speed) + pref.acceleration.log_prob(ass)
                    + pref.acceleration.log_prob(lateral) + self.lane_log_prob(rs, ss)
                    - 0.5 * (centripetal / self.curve_std) ** 2 + self.zone_log_prob(ss, vss, ass if self.pull_away and not self.stopping else None))
        if preds is not None:
            ux, uy, uvx, uvy, uh = preds
            ego = self.ego_in_road(ss, vss, rs, vrs)
            near = self.within_reach(ego, ux, uy, s, valid)  # (S,) the others cannot change any term
            if near.any():
                pick = (slice(None), near)
                log_pref = log_pref + self.traffic_log_prob(ego, ux[pick], uy[pick], uvx[pick], uvy[pick], uh[pick],
                                                            s[pick], valid[pick])
        if peds is not None:
            x, y, _ = self.frame.to_world(ss, rs)
            log_pref = log_pref + self.pedestrian_log_prob(x, y, speed, particles[0], peds)
            if not contingent:  # the open-loop entropy is over every particle's observations
                obs = np.stack([self.site_observation(x[..., t], y[..., t], peds, t) for t in range(h)], axis=2)
        log_pref = np.broadcast_to(log_pref, (m, particles.shape[0], h))
        if contingent:
            return Rollout(log_preference=log_pref, observations=obs, groups=groups, applied=applied[:, : plans.shape[1]])
        if obs is not None:
            return Rollout(log_preference=log_pref, observations=obs)
        return Rollout(log_preference=log_pref, epistemic=np.zeros((m, h)))

    def followers_braking(self, particles: np.ndarray, slots: np.ndarray, valid: np.ndarray,
                          ax: np.ndarray) -> np.ndarray:
        """On SUMO, a vehicle seen behind the ego in its lane going its way (within 30 degrees of
        the route's heading where it is), which can stop ``FOLLOW_GAP`` behind the ego's place now
        at no more than ``FOLLOWER_DECEL``, is predicted to brake so (or harder, as it is seen
        braking): SUMO's drivers follow without collision a leader that brakes no harder than
        their own deceleration (Krauss; 4.5 m/s² and a 2.5 m gap by default), and the ego never
        goes back.  Predicted at its own speed instead, a car 12 m behind made every stop a
        rear-end collision and the ego ran a red light, and one 65 m behind pushed it out of the
        lane its route turns from (SUMO's Ingolstadt net, a netgenerate grid).  One already closer
        than ``FOLLOW_GAP`` is predicted to stop halfway through the gap it has left: on a lane
        SUMO stretches (the Ingolstadt net's 26.9 m for 20.2 m of shape) its cars keep their
        minGap in lane units, and one stood 0.6-0.8 m behind the body of the ego waiting at a red
        light, moving up each time the ego edged forward; predicted at its own speed it touched
        the ego, and the ego pulled away through the red.  A
        follower too fast to stop so keeps its prediction.  Slots (P, S, C), valid (P, S), ax
        (P, S) [m/s^2] -> ax with the followers' braking."""
        ids = slots[..., ID]
        vehicle = (np.maximum(slots[..., ULEN], slots[..., UWID]) > PEDESTRIAN_EXTENT) & valid & (ids >= 0.0)
        if not vehicle.any():
            return ax
        sr = self.frame.to_frame_points(np.stack([slots[..., UX], slots[..., UY]], axis=-1)).reshape(slots.shape[:2] + (2,))
        along = np.cos(slots[..., UHD] - self.frame.to_world(sr[..., 0], 0.0)[2]) > np.cos(np.radians(30.0))
        s_ego, r_ego = float(particles[0, X]), float(particles[0, Y])
        gap = s_ego - sr[..., 0] - (EGO_LENGTH + slots[..., ULEN]) / 2.0  # [m] body gap along the route
        room = np.maximum(gap - FOLLOW_GAP, 0.5 * gap)  # [m] to stop in: short of FOLLOW_GAP, or halfway when closer
        speed = np.hypot(slots[..., UVX], slots[..., UVY])
        need = speed * speed / (2.0 * np.maximum(room, 1e-6))  # [m/s^2] to stop there
        follows = (vehicle & along & (np.abs(sr[..., 1] - r_ego) < self.lane_width / 2.0) & (room > 0.0)
                   & ((speed > WALKING) | (ax > 0.0)) & (need <= FOLLOWER_DECEL))  # moving, or setting off
        return np.where(follows, np.minimum(ax, -need), ax)

    def user_paths(self, particles: np.ndarray, h: int, contingent: bool):
        """What a rollout needs that no plan changes: the pedestrians' paths at the sites
        (:meth:`pedestrian_paths`, None without sites), the live slots (P, S', C) and their
        validity (P, S'), the road users' predicted paths ``preds`` (x, y, vx, vy, heading, each
        (P, S', H); None with no user in the belief) with the standing and going-on copies
        (:meth:`pedestrians_may_stop`, :meth:`vehicles_may_go_on`), and for contingency policies
        what the driver would see of the hidden cars (:meth:`phantom_sight`).

        Worked out once per decision: the planner scores every CEM iteration against the same
        particles, so the result is kept for the particles (compared by value) and horizon it
        was made for, until the next observation (:meth:`condition`) changes what they mean."""
        key = self._paths_key
        if not (key is not None and key[0] == self._epoch and key[1] == h and key[2].shape == particles.shape
                and np.array_equal(key[2], particles)):
            self._paths_key, self._paths = (self._epoch, h, particles.copy()), self._plan_free_paths(particles, h)
        peds, s, valid, preds, sight = self._paths
        if contingent and sight is False:  # first asked for by a contingency policy (open loop needs none)
            sight = None if preds is None else self.phantom_sight(s, preds[0], preds[1], preds[4], valid)
            self._paths = (peds, s, valid, preds, sight)
        return peds, s, valid, preds, sight

    def _plan_free_paths(self, particles: np.ndarray, h: int) -> tuple:
        """:meth:`user_paths` worked out, the hidden cars' sight not yet (False)."""
        peds = self.pedestrian_paths(particles, h) if self.n_sites else None
        s = self._slots(particles)  # (P, S, C)
        live = np.flatnonzero((s[..., VALID] > 0.0).any(axis=0))  # only the slots some particle holds
        s = s[:, live]
        valid = s[..., VALID] > 0.0
        preds = None
        if np.any(valid):
            braking = np.where(s[..., UAX] < 0.0, BRAKING_MARGIN * s[..., UAX], s[..., UAX])  # a braking user may brake harder
            if self.followers_stop:
                braking = self.followers_braking(particles, s, valid, braking)
            preds = self.predict(s[..., UX], s[..., UY], s[..., UVX], s[..., UVY], braking,
                                 s[..., UHD], s[..., UK], h, s[..., UTURN], s[..., UBEND])  # (P, S, H) x, y, vx, vy, heading
            *paths, s, valid = self.pedestrians_may_stop(*preds, s, valid)
            heading = float(self.frame.to_world(particles[0, X], 0.0)[2])  # [rad] the route's at the ego
            *paths, s, valid = self.vehicles_may_go_on(tuple(paths), s, valid, h, heading)
            preds = tuple(paths)
        return peds, s, valid, preds, False

    @staticmethod
    def pedestrians_may_stop(ux, uy, uvx, uvy, uh, slots, valid):
        """Each walking pedestrian (a body no longer and no wider than ``PEDESTRIAN_EXTENT``, faster
        than ``WALKING``) is also predicted standing where it is now: a pedestrian crossing in front
        may stop in the ego's path (SUMO's do, on a crossing, when a vehicle comes), so the driver
        does not plan to pass just behind one.  Paths (P, S, H), slots (P, S, C), valid (P, S) ->
        the same with the standing copies appended along S."""
        walking = ((slots[..., ULEN] <= PEDESTRIAN_EXTENT) & (slots[..., UWID] <= PEDESTRIAN_EXTENT) & valid
                   & (np.hypot(slots[..., UVX], slots[..., UVY]) > WALKING))  # (P, S)
        pick = np.flatnonzero(walking.any(axis=0))
        if not pick.size:
            return ux, uy, uvx, uvy, uh, slots, valid
        stand = lambda a: np.broadcast_to(a[:, pick, :1], a[:, pick].shape)  # noqa: E731 - (P, S', H) at its place
        still = np.zeros(ux[:, pick].shape)
        copies = slots[:, pick].copy()
        copies[..., UVX] = copies[..., UVY] = copies[..., UAX] = 0.0
        return (np.concatenate([ux, stand(ux)], axis=1), np.concatenate([uy, stand(uy)], axis=1),
                np.concatenate([uvx, still], axis=1), np.concatenate([uvy, still], axis=1),
                np.concatenate([uh, stand(uh)], axis=1), np.concatenate([slots, copies], axis=1),
                np.concatenate([valid, walking[:, pick]], axis=1))

    def vehicles_may_go_on(self, preds, slots, valid, h: int, heading: float = 0.0):
        """Each vehicle seen braking before the turn it signals that does not go the ego's way (a
        body longer or wider than ``PEDESTRIAN_EXTENT``, faster than ``WALKING``, decelerating, a
        bend ahead of it -- ``bend_at`` > 0 --, heading more than 60 degrees off the route's
        ``heading`` [rad] at the ego: crossing or oncoming) is also predicted keeping its speed
        along its path: it may be slowing for its turn, not stopping (SUMO's cars slow to an
        internal lane's limit before they turn across the ego's path), so the driver does not
        take a gap in front of one on the strength of its braking.  (A car braking behind the ego
        or ahead of it, or braking in a junction, is not: its braking is for what is in its way.
        Nor is one the world says gives way to the ego at the junction ahead and can still stop
        before its line -- ``RoadUser.gives_way``, SUMO's right of way --: its braking is for the
        ego, whose approach SUMO's drivers yield to; with a keep-speed copy a car on a minor road
        slowing before its turn into the ego's road held the ego, on the priority road, back.)  preds:
        the paths (x, y, vx, vy, heading), each (P, S, H); slots (P, S, C), valid (P, S) -> the
        same with the copies appended along S."""
        crossing = np.cos(slots[..., UHD] - heading) < 0.5
        going = ((np.maximum(slots[..., ULEN], slots[..., UWID]) > PEDESTRIAN_EXTENT) & valid & (slots[..., UAX] < 0.0)
                 & (np.hypot(slots[..., UVX], slots[..., UVY]) > WALKING) & crossing & (slots[..., UBEND] > 0.0)
                 & (slots[..., UYIELD] < 0.5))  # (P, S)
        pick = np.flatnonzero(going.any(axis=0))
        if not pick.size:
            return (*preds, slots, valid)
        copies = slots[:, pick].copy()
        copies[..., UAX] = 0.0
        more = self.predict(copies[..., UX], copies[..., UY], copies[..., UVX], copies[..., UVY], copies[..., UAX],
                            copies[..., UHD], copies[..., UK], h, copies[..., UTURN], copies[..., UBEND])
        paths = [np.concatenate([a, b], axis=1) for a, b in zip(preds, more)]
        return (*paths, np.concatenate([slots, copies], axis=1), np.concatenate([valid, going[:, pick]], axis=1))

    def branched_paths(self, particles: np.ndarray, tree: np.ndarray, branch_of: np.ndarray, peds, sight=None):
        """The ego under contingency policies, step by step: tree (M, B, H, 2), branch_of (P,).

        At each step a particle applies its group's branch (the group: the lowest index whose
        predicted site observations have all been the same as its own,
        :meth:`OcclusionModel.group_paths`), steps the point mass, and sees what it would see from
        there (:meth:`site_observation`, and :meth:`phantom_observation` of the hidden cars of
        ``sight``, :meth:`phantom_sight`); on a straight road (the identity frame) with sites, no
        hidden car and ``planner.compiled`` the fused loop :func:`traffic_kernel.site_paths` does the
        same, and without sites but with hidden cars, in any frame, :func:`traffic_kernel.phantom_paths`.
        Returns s, vs, as (realised), r, vr (M, P, H) in the lane frame, the actions applied
        (M, P, H, 2), the observations (M, P, H, 3K + 3J) and the groups (M, P, H) int."""
        m, _, h, _ = tree.shape
        p = particles.shape[0]
        e = particles[0]
        if self.compiled and self.frame.identity and peds is not None and sight is None:  # the compiled twin (traffic_kernel)
            present, px, py, _ = peds
            targets = np.where(present[..., None, None], np.stack([px, py], axis=-1), self.sites[:, None, :])
            xs, vxs, axs, ys, vys, obs, groups, applied = site_paths(
                float(e[X]), float(e[VX]), float(e[Y]), float(e[VY]), np.ascontiguousarray(tree, dtype=float),
                branch_of, self.dt, np.ascontiguousarray(targets), present, float(self.null), self._box_frame)
            return xs, vxs, axs, ys, vys, applied, obs, groups
        if self.compiled and peds is None and sight is not None:  # the compiled twin (traffic_kernel.phantom_paths)
            targets, holds, boxes = sight
            f = self.frame
            return phantom_paths(float(e[X]), float(e[VX]), float(e[Y]), float(e[VY]), np.ascontiguousarray(tree, dtype=float),
                                 branch_of, self.dt, 0.0 if self.crab is None else float(self.crab), bool(f.identity),
                                 *(np.ascontiguousarray(a, dtype=float) for a in (f.s, f.x, f.y, f.heading, targets)),
                                 np.ascontiguousarray(holds), np.ascontiguousarray(boxes, dtype=float),
                                 np.ascontiguousarray(self.walls, dtype=float).reshape(-1, 4), float(self.null))
        s, vs, r, vr = (np.full((m, p), e[c]) for c in (X, VX, Y, VY))
        ss, vss, ass, rs, vrs = (np.empty((m, p, h)) for _ in range(5))
        applied = np.empty((m, p, h, 2))
        groups = np.empty((m, p, h), dtype=np.int64)
        n_obs = 3 * self.n_sites + (0 if sight is None else 3 * sight[0].shape[0])
        obs = np.empty((m, p, h, n_obs))
        rep = np.zeros((m, p), dtype=np.int64)
        rows = np.arange(m)[:, None]
        for t in range(h):
            groups[:, :, t] = rep
            action = tree[rows, branch_of[rep], t]  # (M, P, 2)
            applied[:, :, t] = action
            s, vs, a_s, r, vr, _ = self._step_ego(s, vs, r, vr, action[..., 0], action[..., 1])
            ss[:, :, t], vss[:, :, t], ass[:, :, t], rs[:, :, t], vrs[:, :, t] = s, vs, a_s, r, vr
            if n_obs:
                x, y, _ = self.frame.to_world(s, r)
                parts = [] if peds is None else [self.site_observation(x, y, peds, t)]
                if sight is not None:
                    parts.append(self.phantom_observation(x, y, sight, t))
                obs[:, :, t] = np.concatenate(parts, axis=-1) if len(parts) > 1 else parts[0]
                rep = OcclusionModel.group_paths(rep, obs[:, :, t])
        return ss, vss, ass, rs, vrs, applied, obs, groups

    # -- pedestrians ----------------------------------------------------------------------------
    def ego_lane(self, ego: np.ndarray) -> tuple[float, float]:
        """The centre [m] and half width [m] of the lane the ego is in (the nearest centre)."""
        centres = self.lanes[:, 0]
        return float(centres[np.argmin(np.abs(centres - ego[Y]))]), self.lane_width / 2.0

    def pedestrian_paths(self, particles: np.ndarray, h: int):
        """Each particle's pedestrians over the next ``h`` steps: present (P, K) bool, x and y
        (P, K, H) [m] in the road frame after each step, and in_path (P, K, H) bool.

        A pedestrian walking (seen at more than ``WALKING``) keeps its velocity; one standing
        (unseen at its site, or seen standing) steps out across the road at the walking speed, away
        from its kerb, when its particle says it crosses, and stands otherwise.  In the ego's path:
        walking across and not yet beyond the far edge of the ego's lane by the clear margin, or
        with its body inside the lane (see the module docstring), at any time during the step."""
        site = self._site_view(particles)
        present = site[..., PRESENT] > 0.5
        vx, vy = site[..., PVX], site[..., PVY]
        walking = np.hypot(vx, vy) > WALKING
        centre, half = self.ego_lane(particles[0])
        away = np.where(self.sites[:, 1] < centre, 1.0, -1.0)  # (K,) +1: from the right kerb towards the left
        steps_out = (site[..., CROSSES] > 0.5) & ~walking
        vx = np.where(walking, vx, 0.0)
        vy = np.where(walking, vy, np.where(steps_out, away * self.walk_speed, 0.0))
        t = self.dt * np.arange(0, h + 1)  # now and after each step
        x = site[..., PX, None] + vx[..., None] * t
        y = site[..., PY, None] + vy[..., None] * t
        direction = np.sign(vy)[..., None]  # across the road: the side it walks to (0 standing)
        crossing = (direction != 0.0) & ~(direction * (y - centre) > half + self.clear_margin)
        in_lane = np.abs(y - centre) < half + PEDESTRIAN_SIZE / 2.0
        path = crossing | in_lane
        during = path[..., :-1] | path[..., 1:]  # at any time during the step (it crosses monotonically)
        return present, x[..., 1:], y[..., 1:], present[..., None] & during

    def site_observation(self, x: np.ndarray, y: np.ndarray, peds, t: int) -> np.ndarray:
        """What the ego sees of the sites from road-frame positions x, y (M, P|1) after step t:
        (M, P, 3K), per site [in sight, the pedestrian's x, y when one is seen there, else the null
        placeholder].  A site (or its pedestrian, where one is) is in sight when the line from the
        ego's centre to it misses every known occluder."""
        present, px, py, _ = peds
        target = np.where(present[..., None], np.stack([px[..., t], py[..., t]], axis=-1), self.sites)  # (P, K, 2)
        eye = np.stack([x, y], axis=-1)[..., None, :]  # (M, P|1, 1, 2)
        visible = geometry.line_of_sight(eye, target[None], self.boxes)  # (M, P, K)
        seen = visible & present[None]
        per_site = np.stack([visible.astype(float), np.where(seen, target[None, ..., 0], self.null),
                             np.where(seen, target[None, ..., 1], self.null)], axis=-1)  # (M, P, K, 3)
        return per_site.reshape(per_site.shape[0], per_site.shape[1], 3 * self.n_sites)

    def pedestrian_log_prob(self, x: np.ndarray, y: np.ndarray, speed: np.ndarray, ego: np.ndarray, peds) -> np.ndarray:
        """The conflict and contact preferences over the ego's road-frame paths x, y and speeds
        (M, P|1, H) [m, m/s] against each particle's pedestrians -> (M, P, H).

        Conflict: a pedestrian in the path within ``conflict_reach`` of the ego's centre along the
        road at any time during a step; its first step costs ``pedestrian_conflict`` at the
        highest speed the ego has in it (entering it, and after every step in it).  Contact: the
        ego's body swept along the road over a step against the pedestrian's ``PEDESTRIAN_SIZE``
        square; its first step costs ``pedestrian_contact`` at the ego's speed then."""
        present, px, py, in_path = peds
        h = x.shape[-1]
        x0 = float(self.frame.to_world(ego[X], ego[Y])[0])  # the ego's road-frame x now
        x_prev = np.concatenate([np.full(x.shape[:2] + (1,), x0), x[..., :-1]], axis=-1)
        lo, hi = x_prev[:, :, None], x[:, :, None]  # (M, P|1, 1, H)
        conflict = np.any((px[None] > lo - self.reach) & (px[None] < hi + self.reach) & in_path[None], axis=2)
        rx, ry = (EGO_LENGTH + PEDESTRIAN_SIZE) / 2.0, (EGO_WIDTH + PEDESTRIAN_SIZE) / 2.0
        touch = np.any((px[None] > lo - rx) & (px[None] < hi + rx) & (np.abs(py[None] - y[:, :, None]) < ry)
                       & present[None, :, :, None], axis=2)
        lateness = np.arange(h) / h
        speed = np.broadcast_to(speed, conflict.shape)
        event = _first(conflict)
        entering = np.concatenate([np.zeros(speed.shape[:2] + (1,)), speed[..., :-1]], axis=-1)  # 0 at the first step
        worst = np.maximum(np.where(event, entering, 0.0), np.where(conflict, speed, 0.0)).max(axis=-1, keepdims=True)
        pref = self.preferences
        return (pref.pedestrian_conflict.log_prob(event, worst, lateness)
                + pref.pedestrian_contact.log_prob(_first(touch), speed, lateness))

    def ego_paths(self, ego: np.ndarray, plans: np.ndarray):
        """The ego of :meth:`_step_ego` under (M, H, 2) plans: the forward speed in closed form, the
        running sum of the commands floored at 0 (the Lindley recursion v_t = max(v_(t-1) + a_t dt,
        0) is S_t - min(0, min_(s<=t) S_s)), positions the trapezoidal sums; the sideways speed in
        closed form too (highway-env's point mass), or on SUMO step by step, held within ``crab``
        times the forward speed.
        Returns x, vx, ax (realised), y, vy, each (M, 1, H)."""
        dt = self.dt
        walk = ego[VX] + dt * np.cumsum(plans[..., 0], axis=1)  # (M, H)
        vx = walk - np.minimum(np.minimum.accumulate(walk, axis=1), 0.0)
        vx_prev = np.concatenate([np.full((plans.shape[0], 1), ego[VX]), vx[:, :-1]], axis=1)
        ax = (vx - vx_prev) / dt
        x = ego[X] + np.cumsum(0.5 * (vx_prev + vx) * dt, axis=1)
        if self.crab is None:  # highway-env: the point mass, in closed form
            vy = ego[VY] + dt * np.cumsum(plans[..., 1], axis=1)
            vy_prev = np.concatenate([np.full((plans.shape[0], 1), ego[VY]), vy[:, :-1]], axis=1)
            y = ego[Y] + np.cumsum(0.5 * (vy_prev + vy) * dt, axis=1)
            return x[:, None], vx[:, None], ax[:, None], y[:, None], vy[:, None]
        if self.compiled:  # the compiled twin (traffic_kernel)
            vy, y = ego_paths_lateral(np.ascontiguousarray(vx), float(ego[VY]), float(ego[Y]),
                                      np.ascontiguousarray(plans[..., 1], dtype=float), dt, float(self.crab))
            return x[:, None], vx[:, None], ax[:, None], y[:, None], vy[:, None]
        vy, y = np.empty_like(vx), np.empty_like(vx)
        v_prev, y_prev = np.full(plans.shape[0], float(ego[VY])), np.full(plans.shape[0], float(ego[Y]))
        for t in range(plans.shape[1]):
            limit = self.crab * vx[:, t]
            vy[:, t] = np.clip(v_prev + dt * plans[:, t, 1], -limit, limit)
            y[:, t] = y_prev + 0.5 * (v_prev + vy[:, t]) * dt
            v_prev, y_prev = vy[:, t], y[:, t]
        return x[:, None], vx[:, None], ax[:, None], y[:, None], vy[:, None]

    def ego_in_road(self, ss, vss, rs, vrs) -> tuple[np.ndarray, ...]:
        """The ego's lane-frame paths (M, 1, H) in the road frame: x, y, heading of its body (the
        frame's), and its velocity vx, vy (the frame's axes at s; the curvature's stretch of the
        lateral offset neglected)."""
        x, y, h = self.frame.to_world(ss, rs)
        if self.frame.identity:
            return x, y, h, vss, vrs
        c, s = np.cos(h), np.sin(h)
        return x, y, h, vss * c - vrs * s, vss * s + vrs * c

    def within_reach(self, ego, ux, uy, slots, valid) -> np.ndarray:
        """(S,) the road users that can touch, crowd or lead any planned path: a user whose distance
        from every plan's position, at every step, exceeds what any term can register (bodies'
        extents plus the clearance, and a time headway's worth of the fastest plan's speed) adds
        exactly nothing to the log preferences and is left out.  The bound: |u_t - e_t| >=
        |u_t - e_0| - max_plans |e_t - e_0|, e_0 the ego's first planned position."""
        x, y, h, vx, vy = (e.reshape(-1, e.shape[-1]) for e in ego)  # (M P, H)
        x0, y0 = x[0, 0], y[0, 0]
        reach = np.max(np.hypot(x - x0, y - y0), axis=0)  # (H,) [m]
        fastest = np.maximum(np.max(vx * np.cos(h) + vy * np.sin(h), axis=0), 0.1)  # (H,) [m/s]
        extent = (slots[..., ULEN] + slots[..., UWID])[..., None] + (EGO_LENGTH + EGO_WIDTH) / 2.0 + 1.0  # (P, S, 1)
        lower = np.hypot(ux - x0, uy - y0) - reach  # (P, S, H) no plan comes closer
        close = (lower - extent <= self.time_headway * fastest) & valid[..., None]
        return close.any(axis=(0, 2))

    def zone_log_prob(self, ss: np.ndarray, vss: np.ndarray, ass: np.ndarray | None = None) -> np.ndarray:
        """``junction_dwell`` · max(0, 1 - v / v_z) at every step the ego's body (its length about
        s) overlaps a conflict zone of the route, v_z = min(``ZONE_SPEED``, ``ZONE_SHARE`` times the
        preferred speed): waiting or crawling inside one costs, driving through does not (on a
        living street whose limit is 2.8 m/s, driving at the limit is not waiting: with 5 m/s the
        ego stood before such a junction for ever), and neither does pulling away through it (with the accelerations
        ``ass``: the steps from which the path slows down no more than ``ZONE_EASE`` while in a zone
        and is through at the horizon -- out of every zone, or at v_z).  So the cost gives
        no reason to put off entering: without that exemption an ego standing at a zone's edge (a
        red light's line) before a long zone with a tight turn would stand there for ever, as every
        start crawls inside for a while; a path that creeps in and stops pays as before.  Not while a
        red stop line stands in the way through the next zone (``stopping``: the caller passes no
        accelerations then): its standing body is met at a crawl, cheaply, and pulling away would
        run it.  On SUMO only (``pull_away``): highway-env's junctions keep the plain cost.
        (...) -> (...), 0 where the route has none."""
        if not self.zones.shape[0]:
            return np.zeros_like(ss)
        half = EGO_LENGTH / 2.0
        inside = np.any((ss[..., None] + half > self.zones[:, 0]) & (ss[..., None] - half < self.zones[:, 1]), axis=-1)
        zone_speed = min(ZONE_SPEED, ZONE_SHARE * self.preferences.speed.mean)  # [m/s] slower is waiting
        cost = np.where(inside, self.junction_dwell * np.maximum(1.0 - vss / zone_speed, 0.0), 0.0)
        if ass is None:
            return cost
        slows = inside & (ass < -ZONE_EASE)
        slows_later = np.flip(np.logical_or.accumulate(np.flip(slows, axis=-1), axis=-1), axis=-1)
        through = (vss[..., -1:] >= zone_speed) | ~inside[..., -1:]
        return np.where(through & ~slows_later, 0.0, cost)

    def lane_log_prob(self, ys: np.ndarray, ss: np.ndarray | None = None) -> np.ndarray:
        """Lane keeping around the nearest lane centre, a swerve within the lane, and the road's
        edges: ys (..., H) [m] -> (..., H).

        A path that ends (its last step) in the lane it starts in (its first step) keeps lane:
        each of its steps farther than ``LANE_TOLERANCE`` from the centre costs ``SWERVE`` ·
        (excess / 0.1 m)² -- a driver keeping its lane does not edge around what is in it, it
        brakes; a path that ends in another lane is changing lanes and pays the triangle only.
        Where the world names the lane the route leaves the road by (``Observation.route_lane``:
        SUMO, on an edge of several lanes), each step in another lane costs ``ROUTE_LANE``: the
        driver keeps to, or changes into, the lane its turn is made from; and a path that starts in
        that lane keeps lane (a path drifting out of it at the horizon's end is no lane change).  Where the lanes cross
        the frame (``Observation.lane_ahead``, with the path's s ``ss`` (..., H) [m]), each lane's
        centre moves along the path as the world says it does ahead.  Where the world also says where the road's lanes
        end (``Observation.lanes_end``: the s of the junction ahead), a step with the body's front
        beyond it has the route's lane alone, so the driver does not pull out into a lane that ends
        at a junction (to go round a pedestrian on the crossing) nor enter the junction out of it;
        and past the road's end (``Observation.road_end``: the route's end on SUMO) it is off the
        road (the ego had fled a car closing from behind past its route's end and off the net)."""
        centres = self.lanes[:, 0]
        if ss is not None and self.lane_ahead is not None:
            k = (ss - self.lanes_at) / LANE_AHEAD_STEP  # (..., H) in samples ahead
            grid = np.arange(self.lane_ahead.shape[1])
            moving = np.stack([np.interp(k, grid, row) for row in self.lane_ahead], axis=-1)  # (..., H, L)
            offset = ys[..., None] - moving
        else:
            offset = ys[..., None] - centres  # (..., H, L)
        index = np.abs(offset).argmin(axis=-1)  # (..., H) the nearest lane at each step
        half = self.lane_width / 2.0
        wanted = int(np.abs(centres - self.route_lane).argmin()) if np.isfinite(self.route_lane) else -1
        beyond = np.zeros(index.shape, dtype=bool)
        if wanted >= 0 and ss is not None and np.isfinite(self.lanes_end):
            beyond = np.broadcast_to(ss + EGO_LENGTH / 2.0 > self.lanes_end, index.shape)
            index = np.where(beyond, wanted, index)
        nearest = np.take_along_axis(offset, index[..., None], axis=-1)[..., 0]
        outside = np.where(beyond, np.abs(nearest) > half, (ys > centres.max() + half) | (ys < centres.min() - half))
        if ss is not None and np.isfinite(self.road_end):  # past the road's end there is no road
            outside = outside | (ss + EGO_LENGTH / 2.0 > self.road_end)
        tri = Triangular(-half, half, 0.0)
        keeps = index[..., :1] == index[..., -1:]  # (..., 1) no lane change in this path
        if wanted >= 0:  # a path that starts in the route's lane keeps it (it does not drift out of it at the horizon)
            keeps = keeps | (index[..., :1] == wanted)
        excess = np.where(keeps, np.maximum(np.abs(nearest) - LANE_TOLERANCE, 0.0), 0.0)
        out = tri.log_prob(nearest) + self.preferences.road_exit.log_prob(outside) - SWERVE * (excess / 0.1) ** 2
        if wanted >= 0:  # SUMO: the route goes on from one lane of several
            out = out - ROUTE_LANE * (index != wanted)
        return out

    def traffic_log_prob(self, ego, ux, uy, uvx, uvy, uh, slots, valid) -> np.ndarray:
        """Collision (graded, once per rollout), clearance and time headway: the ego's road-frame
        paths ``ego`` = (x, y, heading, vx, vy), each (M, 1, H), users (P, S, H) -> (M, P, H).  The users every particle holds alike (the seen ones) are
        scored once and broadcast; only the slots that differ between particles (a hidden car of one
        hypothesis) are scored per particle."""
        shared = np.all(valid, axis=0) & np.all(slots == slots[:1], axis=(0, 2))  # (S,)
        parts = []
        for group, per_particle in ((shared, False), (~shared, True)):
            if not group.any():
                continue
            take = (slice(None), group) if per_particle else (slice(0, 1), group)
            terms = self._pair_terms_compiled if self.compiled else self._pair_terms
            parts.append(terms(ego, ux[take], uy[take], uvx[take], uvy[take], uh[take], slots[take], valid[take],
                               self.exact_bodies, not self.followers_stop))
        hit, impact, depth, gap = parts[0]
        for q in parts[1:]:  # (M, 1, H) with (M, P, H): broadcast
            hit, impact, depth, gap = hit | q[0], np.maximum(impact, q[1]), np.maximum(depth, q[2]), np.minimum(gap, q[3])
        first = hit & ~np.concatenate([np.zeros(hit.shape[:2] + (1,), dtype=bool),
                                       np.logical_or.accumulate(hit, axis=2)[..., :-1]], axis=2)
        h = hit.shape[-1]
        collision = self.preferences.collision.log_prob(first, impact, np.arange(h) / h)
        forward = ego[3] * np.cos(ego[2]) + ego[4] * np.sin(ego[2])  # [m/s] the ego's speed along its heading
        headway = np.maximum(gap, 0.0) / np.maximum(forward, 0.1)
        short = np.maximum(self.time_headway - headway, 0.0)
        return collision - INTRUSION * depth**2 - 0.5 * (short / self.headway_std) ** 2

    @staticmethod
    def _pair_terms_compiled(ego, ux, uy, uvx, uvy, uh, slots, valid, exact=False, rear_clearance=True):
        """:meth:`_pair_terms` by its compiled twin :func:`traffic_kernel.pair_terms`."""
        shape = np.broadcast_shapes(*(np.shape(e) for e in ego))  # (M, Pe, H)
        xs, ys, hs, evx, evy = (np.ascontiguousarray(np.broadcast_to(e, shape), dtype=float) for e in ego)
        users = (np.ascontiguousarray(a, dtype=float) for a in (ux, uy, uvx, uvy, uh))
        return pair_terms(xs, ys, hs, evx, evy, *users, np.ascontiguousarray(slots[..., ULEN]),
                          np.ascontiguousarray(slots[..., UWID]), np.ascontiguousarray(valid), bool(np.all(hs == 0.0)),
                          EGO_LENGTH, EGO_WIDTH, PASSING_TIME, CLEARANCE[0], CLEARANCE[1], LATERAL_MARGIN, bool(exact),
                          bool(rear_clearance))

    @staticmethod
    def _pair_terms(ego, ux, uy, uvx, uvy, uh, slots, valid, exact=False, rear_clearance=True):
        """Per (plan, particle, step), over the given users: any body overlap, the largest relative
        speed of an overlapping pair, the deepest clearance intrusion, and the body gap to the nearest
        vehicle ahead in the ego's lane moving its way (within 60 degrees of its heading) or standing
        -- a car crossing in front is a collision risk, not a leader to keep a time gap to.  Ego: road-frame (x, y, heading, vx, vy),
        each (M, 1, H); users (P', S', H).  Gaps are measured along and across the ego's body, the
        user's body projected on those axes (its half extents |cos| L/2 + |sin| W/2 and
        |sin| L/2 + |cos| W/2 at the relative heading).  With ``exact`` (SUMO: ``exact_bodies``) a
        pair overlaps only if it does on the user's axes too, the ego's body projected on them
        (the separating-axis test of two rectangles), and a user leads only if its lateral gap on
        its own axes is within the margin too: in a tight turn the projection alone had a car
        passing 0.9 m beside the ego overlap it, and one standing 1.3 m beside it lead it.
        Without ``rear_clearance`` (SUMO: ``followers_stop``, its drivers keep their own gap) a
        follower -- a user whose centre is behind the ego's rear, in its lane band, going its way
        or standing -- intrudes no clearance (its overlap still counts): one standing 0.6 m
        behind the ego at a red light made every plan but fleeing through the red cost 32 nats a
        step."""
        xs, ys, hs, evx, evy = (e[:, :, None, :] for e in ego)  # (M, 1, 1, H)
        length, width = slots[..., ULEN][..., None], slots[..., UWID][..., None]  # (P', S', 1)
        wx, wy = ux[None] - xs, uy[None] - ys  # (M, P', S', H)
        if np.all(hs == 0.0):  # a straight road along x: the road frame is the ego's
            dx, dy, fwd = wx, wy, uvx[None]
            along, across = length, width
            keep_x, keep_y = along, across
        else:
            c, s = np.cos(hs), np.sin(hs)
            dx, dy, fwd = c * wx + s * wy, c * wy - s * wx, c * uvx[None] + s * uvy[None]
            rel_c, rel_s = np.abs(np.cos(uh[None] - hs)), np.abs(np.sin(uh[None] - hs))
            along, across = rel_c * length + rel_s * width, rel_s * length + rel_c * width
            # a user crossing the ego's way (more than 30 degrees apart) is kept clear of by
            # PASSING_TIME before and after it passes: its body stretched along its motion
            stretch = np.where(rel_s > 0.5, 2.0 * PASSING_TIME * np.hypot(uvx, uvy)[None], 0.0)
            keep_x, keep_y = along + rel_c * stretch, across + rel_s * stretch
        every = bool(valid.all())  # (the usual case: the shared, seen users) no mask to apply
        v = valid[None, :, :, None]
        gap_x = np.abs(dx) - (along + EGO_LENGTH) / 2.0  # body gaps along and across (< 0 overlapping)
        gap_y = np.abs(dy) - (across + EGO_WIDTH) / 2.0
        overlap = (gap_x < 0.0) & (gap_y < 0.0)
        if exact and not np.all(hs == 0.0):  # SUMO: they overlap only if they do on the user's axes too
            cu, su = np.cos(uh[None]), np.sin(uh[None])
            qx, qy = cu * wx + su * wy, cu * wy - su * wx  # the ego's offset in the user's frame (sign aside)
            ugap_y = np.abs(qy) - (rel_s * EGO_LENGTH + rel_c * EGO_WIDTH + width) / 2.0
            overlap &= (np.abs(qx) - (rel_c * EGO_LENGTH + rel_s * EGO_WIDTH + length) / 2.0 < 0.0) & (ugap_y < 0.0)
        else:
            ugap_y = gap_y
        if not every:
            overlap &= v
        keep_gx = np.abs(dx) - (keep_x + EGO_LENGTH) / 2.0  # the gaps to the body kept clear of
        keep_gy = np.abs(dy) - (keep_y + EGO_WIDTH) / 2.0
        # the shallower intrusion of the two clearances: min(clip(1 - a), clip(1 - b)) = clip(1 - max(a, b))
        depth = np.clip(1.0 - np.maximum(keep_gx / CLEARANCE[0], keep_gy / CLEARANCE[1]), 0.0, 1.0)
        hit = overlap.any(axis=2)
        if hit.any():  # the speed at which they meet
            rel = np.where(overlap, np.hypot(uvx[None] - evx, uvy[None] - evy), 0.0).max(axis=2)
        else:
            rel = np.zeros(hit.shape)
        speed_u = np.hypot(uvx, uvy)[None]
        going_our_way = (fwd >= 0.5 * speed_u) | (speed_u < 0.5)  # within 60 degrees of our heading, or standing
        ahead = (dx > 0.0) & (gap_y < LATERAL_MARGIN) & (ugap_y < LATERAL_MARGIN) & going_our_way  # not oncoming
        if not rear_clearance:  # a follower in the ego's lane keeps its own clearance
            depth = np.where((dx < -EGO_LENGTH / 2.0) & (gap_y < LATERAL_MARGIN) & going_our_way, 0.0, depth)
        if not every:
            ahead &= v
            depth = np.where(v, depth, 0.0)
        return hit, rel, depth.max(axis=2), np.where(ahead, gap_x, np.inf).min(axis=2)

    # -- policies considered first --------------------------------------------------------------
    def candidate_plans(self, particles: np.ndarray, branches: int, horizon: int) -> np.ndarray:
        """Structured candidates (C, B, H, 2): staying in the ego's lane (back to its centre and at
        rest across it: :meth:`centre_profile`) or changing to each adjacent
        lane (its own direction's or a shared one), each with keeping the speed, returning to the
        preferred speed (comfortably, or at the acceleration bound to take a gap), braking at half
        the bound, an emergency stop at the bound, or stopping just before the next conflict zone
        of the route.  A lane change moves to the
        next lane centre in 3 s (a smooth lateral acceleration profile)."""
        v0, y0 = float(particles[0, VX]), float(particles[0, Y])
        low, high = self.action_space.low[0], self.action_space.high[0]
        lat = [None] + [c for c in self.lanes[self.lanes[:, 1] > 0, 0] if 0.5 * self.lane_width < abs(c - y0) < 1.5 * self.lane_width]
        out = []
        brakes = [self.braking_profile(v0, rate, horizon) for rate in (0.5 * low, low)]
        s0 = float(particles[0, X])
        ahead = self.zones[self.zones[:, 0] > s0 + EGO_LENGTH / 2.0, 0] if self.zones.shape[0] else np.zeros(0)
        if ahead.size:  # stop with the body just before the next conflict zone
            room = float(ahead.min()) - (s0 + EGO_LENGTH / 2.0) - 0.5
            if room > 0.5 and v0 > 0.1:
                brakes.append(self.braking_profile(v0, max(-v0 * v0 / (2.0 * room), low), horizon))
        centre, _ = self.ego_lane(particles[0])
        for target in lat:
            lateral = (self.centre_profile(centre - y0, float(particles[0, VY]), horizon) if target is None
                       else self.lane_change_profile(target - y0, horizon))
            for lon in [np.zeros(horizon), self.track_profile(v0, horizon), self.track_profile(v0, horizon, high)] + brakes:
                out.append(np.stack([lon, lateral], axis=-1))
        plans = np.clip(np.array(out), self.action_space.low, self.action_space.high)
        plans = np.repeat(plans[:, None], branches, axis=1)
        if not self.n_sites:
            return plans
        plans = np.concatenate([plans, self.pedestrian_candidates(particles, branches, horizon)])
        _, first = np.unique(plans.reshape(plans.shape[0], -1), axis=0, return_index=True)
        return plans[np.sort(first)]  # each distinct plan once, in the order made

    def pedestrian_candidates(self, particles: np.ndarray, branches: int, horizon: int) -> np.ndarray:
        """Candidates for the site hypotheses (C', B, H, 2), in the ego's lane.  Branch b serves
        particle b (the last branch the rest).  A branch whose hypothesis has a pedestrian in the
        path ahead gets a stop before its conflict zone (within 100, 80 and 60 % of the distance)
        or braking over the whole horizon at half the bound or at it (a branch's first steps are its
        group's trunk, so it brakes from the step it splits off); one without gets a free profile:
        hold the speed, return to the preferred one, or edge forward at ``CREEP_SPEED`` (into view
        of a site).  Every free/stop pairing is a candidate, and so is every branch stopping for the
        nearest zone of any hypothesis."""
        v0, x0 = float(particles[0, VX]), float(particles[0, X])
        low = self.action_space.low[0]
        _, px, _, in_path = self.pedestrian_paths(particles, horizon)
        start = px[..., 0]  # (P, K) a crossing pedestrian keeps its place along the road
        ahead = in_path.any(axis=-1) & (start + self.reach > x0)
        zone = np.where(ahead, start - self.reach - x0, np.inf).min(axis=1)  # (P,) [m] the centre stays behind
        zones = [zone[min(b, zone.size - 1)] if b < branches - 1 else zone[b:].min() for b in range(branches)]

        def stops(d: float) -> list[np.ndarray]:
            near = [self.braking_profile(v0, max(-v0 * v0 / (2.0 * f * d), low), horizon)
                    for f in (1.0, 0.8, 0.6)] if d > 0.0 and v0 > 0.0 else []
            return near + [np.full(horizon, 0.5 * low), np.full(horizon, low)]

        free = [np.zeros(horizon), self.track_profile(v0, horizon),
                self.track_profile(v0, horizon, 1.0, target=CREEP_SPEED)]
        out = []
        for f in free:
            options = [stops(z) if np.isfinite(z) else [f] for z in zones]
            for i in range(max(len(o) for o in options)):
                out.append([o[min(i, len(o) - 1)] for o in options])
        nearest = min(zones)
        if np.isfinite(nearest):
            out += [[q] * branches for q in stops(nearest)]
        lon = np.array(out)  # (C', B, H)
        return np.clip(np.stack([lon, np.zeros_like(lon)], axis=-1), self.action_space.low, self.action_space.high)

    def braking_profile(self, v0: float, rate: float, horizon: int) -> np.ndarray:
        """(H,) a constant deceleration ``rate`` [m/s^2] (< 0) until the point mass stands, then 0."""
        out = np.zeros(horizon)
        out[: min(horizon, int(np.ceil(v0 / (-rate * self.dt) - 1e-9)))] = rate
        return out

    def lane_change_profile(self, offset: float, horizon: int, duration: float = 3.0) -> np.ndarray:
        """(H,) lateral accelerations that move the point mass by ``offset`` [m] in ``duration`` s
        and stop it there (a sine pulse: a(t) = 2π d / T² sin(2π t / T))."""
        n = min(horizon, int(round(duration / self.dt)))
        t = (np.arange(n) + 0.5) * self.dt
        out = np.zeros(horizon)
        out[:n] = 2.0 * np.pi * offset / duration**2 * np.sin(2.0 * np.pi * t / duration)
        return out

    def centre_profile(self, offset: float, vr0: float, horizon: int, omega: float = CENTRE_OMEGA) -> np.ndarray:
        """(H,) lateral accelerations that bring the point mass from ``offset`` [m] beside its lane's
        centre (centre minus position) at lateral speed ``vr0`` [m/s] back to rest on the centre: a
        critically damped return, a = omega^2 e - 2 omega v (e the remaining offset), integrated as
        :meth:`ego_paths` integrates; all zeros within ``CENTRE_DEADBAND`` of the centre at less
        than ``CENTRE_DEADBAND`` per second across (settled: it holds its course)."""
        out, e, v = np.zeros(horizon), float(offset), float(vr0)
        if abs(e) < CENTRE_DEADBAND and abs(v) < CENTRE_DEADBAND:
            return out
        for t in range(horizon):
            out[t] = omega * omega * e - 2.0 * omega * v
            v_next = v + out[t] * self.dt
            e -= 0.5 * (v + v_next) * self.dt
            v = v_next
        return out

    def track_profile(self, v0: float, horizon: int, rate: float = 1.5, target: float | None = None) -> np.ndarray:
        """(H,) accelerations that bring the speed to ``target`` [m/s] (default the preferred one) at up
        to ``rate`` m/s^2 (1.5: a comfortable return; the bound: taking a gap in crossing traffic)."""
        v, out = v0, np.zeros(horizon)
        goal = self.preferences.speed.mean if target is None else target
        for t in range(horizon):
            out[t] = min(max((goal - v) / self.dt, -rate), rate)  # np.clip's value, without its per-call cost
            v = max(v + out[t] * self.dt, 0.0)
        return out

    def set_preferred_speed(self, speed: float) -> None:
        """The road's speed limit as the preferred speed (when the scenario does not set one)."""
        self.preferences = dataclasses.replace(self.preferences, speed=Gaussian(speed, self.preferences.speed.std))


def _first(event: np.ndarray) -> np.ndarray:
    """The first True of each rollout along the last axis (the step an event first happens)."""
    before = np.logical_or.accumulate(event, axis=-1)
    return event & ~np.concatenate([np.zeros(event.shape[:-1] + (1,), dtype=bool), before[..., :-1]], axis=-1)
