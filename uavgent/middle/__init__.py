"""Middle layer: the supervisor that checks the swarm every Δt against the intent and
corrects it (paper §3.2).

* :mod:`.supervisor` -- :class:`~.supervisor.Supervisor` (the layer's state and steps) and
  :class:`~.supervisor.SupervisorConfig`;
* :mod:`.plans` -- groups, plans and one planner per mode (track / stationary / search);
* :mod:`.verifier` -- :class:`~.verifier.Decision` with its
  :class:`~.verifier.DecisionKind`, the :class:`~.verifier.Verifier` protocol and the
  embedded :class:`~.verifier.RuleVerifier`;
* :mod:`.assignment` -- drones to groups and slots; :mod:`.search` -- coverage search.
"""
