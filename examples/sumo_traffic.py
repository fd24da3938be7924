"""The active-inference ego in the SUMO urban street, among SUMO's own cars, buses and pedestrians."""

from pathlib import Path

from aif_traffic import load_scenario, run_scenario

scenario = load_scenario(Path(__file__).resolve().parent.parent / "scenarios" / "urban_bus_stop.toml",
                         ["duration=16.0"])  # the approach to the stopped bus
trajectory = run_scenario(scenario, seed=0)
near_bus = (trajectory.column("x") > 250.0) & (trajectory.column("x") < 318.0)
print(f"backend {trajectory.backend}: slowest {trajectory.column('speed')[near_bus].min():.2f} m/s before the bus, "
      f"collision {trajectory.metrics['collision']}, decision {trajectory.timing['decision_median_ms']:.0f} ms, "
      f"SUMO step {trajectory.timing['world_step_median_ms']:.1f} ms")
