"""The Python API in ten lines: load a scenario, run it on highway-env, read the trajectory."""

from pathlib import Path

from aif_traffic import load_scenario, make_agent, make_world, run_episode

here = Path(__file__).resolve().parent
scenario = load_scenario(here.parent / "scenarios" / "occlusion_1c.toml", ["belief.p_pedestrian=0.05"])
world = make_world(scenario)  # make_world(scenario, backend="sumo") for SUMO
trajectory = run_episode(world, make_agent(scenario, seed=1))  # the world's scenario, the agent's seed
world.close()
print(f"saw behind the bus at t = {trajectory.metrics['resolve_time']:.1f} s, "
      f"slowest {trajectory.metrics['min_speed']:.2f} m/s, moved {trajectory.metrics['max_left']:.2f} m left")
print("wrote", trajectory.to_csv(Path("out") / "example_run.csv"))
