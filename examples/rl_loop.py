"""A stable-baselines3-style loop over the normalised envs: vectorised, episode statistics recorded,
random actions where a learner's would go (nothing is trained).

``aif_traffic/GazeLaneNormalized-v0`` takes ``{"motion": [-1, 1]², "gaze": 0 or 1}``;
``aif_traffic/OccludedPedestrianNormalized-v0`` a Box in [-1, 1]².  Each env is built from a
scenario file (a shipped name or a path) and truncates at its duration (env.spec.max_episode_steps).
"""

import gymnasium
import numpy as np
from gymnasium.wrappers import RecordEpisodeStatistics

import aif_traffic  # noqa: F401  (registers the aif_traffic/... ids)

for env_id, scenario in [("aif_traffic/OccludedPedestrianNormalized-v0", "occlusion_1c"),
                         ("aif_traffic/GazeLaneNormalized-v0", "timesharing_vts")]:
    envs = gymnasium.make_vec(env_id, num_envs=2, vectorization_mode="sync", wrappers=[RecordEpisodeStatistics],
                              scenario=scenario, config={"duration": 2.0})  # 2 s episodes: 10 steps
    envs.action_space.seed(0)
    obs, infos = envs.reset(seed=0)
    returns, lengths = [], []
    for _ in range(25):  # two and a half episodes per env
        actions = envs.action_space.sample()  # a policy's actions would go here: policy(obs)
        obs, rewards, terminated, truncated, infos = envs.step(actions)
        if "episode" in infos:  # RecordEpisodeStatistics: at the end of an episode, per env
            done = infos["_episode"]
            returns += infos["episode"]["r"][done].tolist()
            lengths += infos["episode"]["l"][done].tolist()
    envs.close()
    print(f"{env_id}: observations {obs.shape} {obs.dtype}, {len(returns)} episodes, "
          f"lengths {sorted(set(lengths))}, mean return {np.mean(returns):.2f}")
