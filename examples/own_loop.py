"""The agent driving the ego of a plain gymnasium loop you wrote yourself.

The env is built from the scenario file (``scenario=``) with physical commands (m/s², as the
driver gives them); it speaks highway-env's frame (y to the driver's right) and a flat float32
observation vector; two helpers of the highway adapter translate to and from the agent's
road-frame records (y to the left, as in the CSVs).
"""

from pathlib import Path

import gymnasium

import aif_traffic  # noqa: F401  (registers aif_traffic/OccludedPedestrian-v0)
from aif_traffic import load_scenario, make_agent
from aif_traffic.adapters.highway import occlusion_action, occlusion_observation

path = Path(__file__).resolve().parent.parent / "scenarios" / "occlusion_pedestrian.toml"
scenario = load_scenario(path)
env = gymnasium.make("aif_traffic/OccludedPedestrian-v0", scenario=path, config={"physical_actions": True},
                     render_mode="rgb_array")
agent = make_agent(scenario, seed=0)

vec, info = env.reset(seed=0)
t = 0.0
observation = occlusion_observation(vec, scenario, t)
agent.reset(observation)
terminated = truncated = False
closest, conflict = float("inf"), False
while not (terminated or truncated):
    action, diagnostics = agent.act(observation)
    vec, reward, terminated, truncated, info = env.step(occlusion_action(action))
    t += 0.2
    observation = occlusion_observation(vec, scenario, t)
    conflict |= info["conflict"]
    if info["ped_gap"] is not None:
        closest = min(closest, info["ped_gap"])
frame = env.render()
env.close()
print(f"{t:.1f} s: x = {observation.x:.1f} m, belief in the pedestrian {diagnostics.belief['p_pedestrian']:.2f}, "
      f"closest approach {closest:.2f} m, any conflict {conflict}, last frame {frame.shape}")
