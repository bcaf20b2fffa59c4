"""Middle layer: the supervisor that checks the swarm every Δt against the intent and
corrects it (paper §3.2)."""
