"""Anytime search (paper section V): states (:mod:`.state`), ANA* with epsilon-greedy expansion
(:mod:`.ana_star`) and the eq. (7) heuristics (:mod:`.heuristic`)."""
