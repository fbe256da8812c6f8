"""ANA* (Anytime Nonparametric A*, van den Berg et al. 2011) with epsilon-greedy expansion.

ANA* expands the open state of largest e(s) = (G - g(s)) / h(s), G being the cost of the best
solution so far (infinite at first, where ties go to the smallest h: a greedy, depth-first-like
search). Each solution lowers G; open states with g + h >= G are pruned and the search goes on,
so solutions only improve. With probability epsilon (paper section V, [38]) a uniformly random open
state is expanded instead; that never prunes anything, so ANA*'s guarantees hold.

A greedy first solution can be dear, and with G far above every g(s) e(s) is nearly G / h(s):
greedy again, so improving on it can take longer than the budget. ``dear_ratio`` R marks a
solution costing more than R h(start) (h is a lower bound, so R bounds the suboptimality) as dear:
while only dear solutions exist the search keeps e(s) infinite, pruned at G, and orders by
h + g / W, which sees edge costs.

The search is generic: a :class:`SearchProblem` gives the start, keys, successors, heuristic and
goal test; payload states are opaque to it.
"""

from __future__ import annotations

import heapq
import itertools
import time
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from planner.errors import ConfigError


@dataclass
class SearchContext:
    """What a successor generator may use to skip work.

    Attributes:
        deadline: ``time.perf_counter()`` value after which to stop generating [s].
        G: cost of the best solution so far (inf before the first).
        g_of: best known cost of a key (inf when unseen).
    """

    deadline: float
    G: float
    g_of: Callable[[Hashable], float]


class SearchProblem(Protocol):
    """The graph: ``successors`` yields (child state, edge cost >= 0) pairs."""

    def start(self) -> Any: ...
    def key(self, state: Any) -> Hashable: ...
    def successors(self, state: Any, ctx: SearchContext) -> Iterable[tuple[Any, float]]: ...
    def heuristic(self, state: Any) -> float: ...
    def is_goal(self, state: Any) -> bool: ...


@dataclass
class Solution:
    """One improving solution: found ``found_at_s`` [s] after the search started."""

    found_at_s: float
    cost: float
    state: Any
    expansions: int
    bound: float  # ANA*'s suboptimality bound E at that time (G / E is a lower bound)


@dataclass
class SearchResult:
    solutions: list[Solution] = field(default_factory=list)
    expansions: int = 0
    generated: int = 0
    elapsed_s: float = 0.0
    exhausted: bool = False
    timed_out: bool = False


class AnaStar:
    """Anytime search over a :class:`SearchProblem`.

    Args:
        epsilon: probability of expanding a random open state (0 <= epsilon < 1).
        seed: seed of the epsilon-greedy random generator.
        time_limit: wall-clock budget [s].
        max_expansions: cap on expansions (None: unlimited).
        greedy_weight: W of the tie-break among equal e(s), which orders the greedy phase (e(s)
            infinite for every state): h + g / W (None: h alone, the paper's greedy search,
            blind to edge costs until a solution exists).
        dear_ratio: R, or None. None: the greedy phase ends with the first solution and W orders
            it from the start. A number: the greedy phase before the first solution orders by
            h alone (the paper's), and it goes on, ordered by h + g / W and pruned at G, while
            every solution found costs more than R h(start).
    """

    def __init__(
        self,
        problem: SearchProblem,
        epsilon: float = 0.1,
        seed: int = 0,
        time_limit: float = 30.0,
        max_expansions: int | None = None,
        greedy_weight: float | None = None,
        dear_ratio: float | None = None,
    ):
        if not 0.0 <= epsilon < 1.0:
            raise ConfigError(f"epsilon must be in [0, 1), got {epsilon!r}")
        if not time_limit > 0:
            raise ConfigError(f"time_limit must be > 0 [s], got {time_limit!r}")
        self.problem, self.epsilon, self.time_limit = problem, float(epsilon), float(time_limit)
        self.max_expansions = max_expansions
        if greedy_weight is not None and not greedy_weight > 0:
            raise ConfigError(f"greedy_weight must be > 0 or None, got {greedy_weight!r}")
        if dear_ratio is not None and not (dear_ratio >= 1 and greedy_weight is not None):
            raise ConfigError(
                f"dear_ratio must be >= 1 with a greedy_weight, or None; got {dear_ratio!r} "
                f"(greedy_weight {greedy_weight!r})"
            )
        self.inv_w = 0.0 if greedy_weight is None else 1.0 / float(greedy_weight)
        self.dear_ratio = dear_ratio
        self.rng = np.random.default_rng(seed)

    def run(self) -> SearchResult:
        p = self.problem
        t0 = time.perf_counter()
        deadline = t0 + self.time_limit
        res = SearchResult()
        G, E = np.inf, np.inf
        g: dict[Hashable, float] = {}
        states: dict[Hashable, Any] = {}
        hval: dict[Hashable, float] = {}
        version: dict[Hashable, int] = {}
        pool: list[Hashable] = []  # open keys, for uniform random picks
        where: dict[Hashable, int] = {}
        heap: list[tuple] = []
        tie = itertools.count()

        # greedy: no solution within dear_ratio h(start) yet (e(s) is infinite for every state)
        greedy = True
        inv_w = self.inv_w if self.dear_ratio is None else 0.0

        def e_of(k):
            h = hval[k]
            return np.inf if h <= 0 or greedy else (G - g[k]) / h

        def entry(k):
            """The heap entry of open key ``k`` at its current version."""
            return (-e_of(k), hval[k] + inv_w * g[k], next(tie), k, version[k])

        def push(k):
            version[k] = version.get(k, 0) + 1
            heapq.heappush(heap, entry(k))
            if k not in where:
                where[k] = len(pool)
                pool.append(k)

        def remove(k):
            i = where.pop(k)
            last = pool.pop()
            if last != k:
                pool[i] = last
                where[last] = i
            version[k] = version.get(k, 0) + 1  # invalidates its heap entries

        def pop_best():
            while heap:
                _, _, _, k, v = heapq.heappop(heap)
                if version.get(k) == v and k in where:
                    return k
            return None

        ctx = SearchContext(deadline, G, lambda k: g.get(k, np.inf))
        s0 = p.start()
        k0 = p.key(s0)
        g[k0], states[k0], hval[k0] = 0.0, s0, float(p.heuristic(s0))
        push(k0)
        while pool:
            if time.perf_counter() >= deadline:
                res.timed_out = True
                break
            if self.max_expansions is not None and res.expansions >= self.max_expansions:
                break
            if self.epsilon > 0 and self.rng.random() < self.epsilon:
                k = pool[int(self.rng.integers(len(pool)))]
            else:
                k = pop_best()
                if k is None:
                    break
                E = min(E, e_of(k))
            remove(k)
            s = states[k]
            if p.is_goal(s):
                G = g[k]
                sol = Solution(time.perf_counter() - t0, G, s, res.expansions, E)
                res.solutions.append(sol)
                if self.dear_ratio is None:
                    greedy = False
                else:
                    greedy = G > self.dear_ratio * hval[k0]
                    inv_w = self.inv_w
                # prune and re-key: ANA*'s UpdateOpen
                for kk in list(pool):
                    if g[kk] + hval[kk] >= G:
                        remove(kk)
                heap = []
                for kk in pool:
                    version[kk] += 1
                    heap.append(entry(kk))
                heapq.heapify(heap)
                continue
            res.expansions += 1
            ctx.G = G
            gs = g[k]
            for child, cost in p.successors(s, ctx):
                res.generated += 1
                kc = p.key(child)
                gc = gs + float(cost)
                if gc < g.get(kc, np.inf):
                    hc = float(p.heuristic(child))
                    if not np.isfinite(hc):
                        continue
                    g[kc], states[kc], hval[kc] = gc, child, hc
                    if gc + hc < G:
                        push(kc)
        else:
            res.exhausted = True
        res.elapsed_s = time.perf_counter() - t0
        return res
