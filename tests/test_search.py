"""ANA* with epsilon-greedy on toy graphs, the state grid and the heuristics."""

from __future__ import annotations

import itertools
import time

import numpy as np
import pytest
from scipy.sparse.csgraph import dijkstra

from planner.contact import Contact, Stance
from planner.errors import ConfigError
from planner.scenes import make_scene
from planner.search.ana_star import AnaStar
from planner.search.heuristic import DijkstraHeuristic, EuclideanHeuristic
from planner.search.state import StateGrid


class GridGraph:
    """8-connected n x n grid with random positive edge weights; goal at the far corner."""

    def __init__(self, n=25, seed=0, goal=True, delay=0.0):
        rng = np.random.default_rng(seed)
        self.n, self.goal, self.delay = n, goal, delay
        self.w = rng.uniform(1.0, 3.0, size=(n, n))  # cost of entering a cell times step length

    def start(self):
        return (0, 0)

    def key(self, s):
        return s

    def is_goal(self, s):
        return self.goal and s == (self.n - 1, self.n - 1)

    def heuristic(self, s):
        return float(np.hypot(self.n - 1 - s[0], self.n - 1 - s[1]))  # admissible (w >= 1)

    def successors(self, s, ctx):
        if self.delay:
            time.sleep(self.delay)
        out = []
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                x, y = s[0] + dx, s[1] + dy
                if (dx or dy) and 0 <= x < self.n and 0 <= y < self.n:
                    out.append(((x, y), float(np.hypot(dx, dy) * self.w[x, y])))
        return out

    def optimum(self):
        n = self.n
        rows, cols, w = [], [], []
        for x in range(n):
            for y in range(n):
                for c, cost in self.successors((x, y), None):
                    rows.append(x * n + y)
                    cols.append(c[0] * n + c[1])
                    w.append(cost)
        from scipy.sparse import coo_matrix

        g = coo_matrix((w, (rows, cols)), shape=(n * n, n * n)).tocsr()
        return dijkstra(g, indices=0)[n * n - 1]


@pytest.mark.parametrize("epsilon", [0.0, 0.1, 0.3])
def test_ana_star_reaches_the_optimum_with_monotone_solutions(epsilon):
    g = GridGraph(n=20, seed=1)
    res = AnaStar(g, epsilon=epsilon, seed=0, time_limit=20.0).run()
    costs = [s.cost for s in res.solutions]
    times = [s.found_at_s for s in res.solutions]
    assert res.exhausted and costs
    assert all(b < a for a, b in itertools.pairwise(costs))
    assert all(b >= a for a, b in itertools.pairwise(times))
    assert costs[-1] == pytest.approx(g.optimum(), rel=1e-9)
    assert len(costs) >= 1


def test_ana_star_first_solution_is_greedy_and_fast():
    g = GridGraph(n=30, seed=2)
    res = AnaStar(g, epsilon=0.0, time_limit=10.0).run()
    assert res.solutions[0].expansions < 100  # depth-first-like first solution


def test_time_limit_honoured_within_ten_percent():
    g = GridGraph(n=400, seed=0, goal=False, delay=0.002)
    limit = 0.5
    t0 = time.perf_counter()
    res = AnaStar(g, epsilon=0.1, time_limit=limit).run()
    elapsed = time.perf_counter() - t0
    assert res.timed_out and not res.solutions
    assert elapsed <= 1.1 * limit


def test_epsilon_greedy_reproducible_from_seed():
    def run(seed):
        r = AnaStar(
            GridGraph(n=20, seed=3), epsilon=0.3, seed=seed, time_limit=20.0, max_expansions=150
        ).run()
        return [(s.cost, s.expansions) for s in r.solutions], r.expansions

    assert run(7) == run(7)
    assert any(run(s) != run(7) for s in (1, 2, 3))


def test_exhausted_without_goal():
    res = AnaStar(GridGraph(n=8, goal=False), time_limit=10.0).run()
    assert res.exhausted and not res.solutions and res.expansions >= 64  # ANA* re-opens states


def test_state_grid_keys():
    grid = StateGrid()

    def st(dx=0.0, yaw=0.0):
        return Stance.of(
            Contact("left_foot", [dx, 0.1, 0], [0, 0, yaw]),
            Contact("right_foot", [0, -0.1, 0], [0, 0, 0]),
        )

    assert grid.key(st(0.01)) == grid.key(st(0.0))
    assert grid.key(st(0.06)) != grid.key(st(0.0))
    assert grid.key(st(yaw=np.deg2rad(10))) == grid.key(st())
    assert grid.key(st(yaw=np.deg2rad(20))) != grid.key(st())
    assert grid.key(st(yaw=np.pi - 1e-9)) == grid.key(st(yaw=-np.pi))


def test_dijkstra_heuristic_blocks_walls_and_keeps_gaps():
    env = make_scene("rubble_corridor", seed=0)
    h = DijkstraHeuristic(env)
    d = h.distance(np.array([[0.0, 0.0], [1.0, 0.0], [3.4, 0.0], [1.0, 0.7]]), np.zeros(4))
    assert d[2] == 0.0 and d[0] > d[1] > 0 and np.isinf(d[3])
    assert d[0] == pytest.approx(3.4 - 0.25, abs=0.25)
    gap = make_scene("wide_gap")
    hg = DijkstraHeuristic(gap)
    assert np.isfinite(hg.distance(np.array([[0.85, 0.0]]), 0.0)[0])  # over the gap
    e = EuclideanHeuristic(gap)
    assert e.distance(np.array([[0.0, 0.0]]))[0] == pytest.approx(1.8 - 0.3)


class DearShortcut(GridGraph):
    """A grid whose diagonal, the greedy search's straight line to the goal, costs 1,000 a cell:
    like a steep tile on the direct route, cheap only to a search blind to edge costs."""

    def __init__(self, n=15):
        super().__init__(n, seed=1)
        for i in range(1, n - 1):
            self.w[i, i] = 1000.0


def test_greedy_weight_makes_the_first_solution_see_edge_costs():
    g = DearShortcut()
    first = {}
    for w in (None, 1.0):
        res = AnaStar(g, epsilon=0.0, time_limit=60.0, max_expansions=20000, greedy_weight=w).run()
        first[w] = res.solutions[0]
        assert res.exhausted and res.solutions[-1].cost == pytest.approx(g.optimum())
    assert first[None].cost > 1000  # pure h walks the diagonal
    assert first[1.0].cost < 3 * g.optimum()  # h + g / 1 is A*'s order: near the optimum
    with pytest.raises(ConfigError, match="greedy_weight must be > 0"):
        AnaStar(g, greedy_weight=0.0)


def run_of(g, **kw):
    res = AnaStar(g, epsilon=0.0, time_limit=60.0, max_expansions=20000, **kw).run()
    return res, [(x.cost, x.expansions) for x in res.solutions]


def test_a_dear_first_solution_sends_the_search_back_to_a_cost_aware_order():
    g = DearShortcut()
    _, paper_sols = run_of(g)
    h0 = g.heuristic(g.start())
    dear, dear_sols = run_of(g, greedy_weight=1.0, dear_ratio=5.0)
    assert paper_sols[0][0] > 5.0 * h0  # the paper's first solution is dear ...
    assert dear_sols[0] == paper_sols[0]  # ... and found the same way, as fast
    # the next one is found in A*'s order (h + g / 1): the optimum, which ANA* reaches later
    assert dear_sols[1][0] == pytest.approx(g.optimum())
    assert paper_sols[1][0] > 1.05 * g.optimum()
    assert len(dear_sols) == 2
    assert dear.exhausted
    # a first solution within the ratio leaves the paper's search as it is
    _, cheap = run_of(g, greedy_weight=1.0, dear_ratio=paper_sols[0][0] / h0 + 1.0)
    assert cheap == paper_sols
    for bad in ({"dear_ratio": 0.5, "greedy_weight": 1.0}, {"dear_ratio": 5.0}):
        with pytest.raises(ConfigError, match="dear_ratio must be >= 1 with a greedy_weight"):
            AnaStar(g, **bad)
