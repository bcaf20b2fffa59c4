"""Run layer (the edge): the mission clock loop, LLM call scheduling, scenario files,
events, run reports and plots."""
