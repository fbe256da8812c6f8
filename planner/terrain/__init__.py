"""Terrain: planar convex polygonal surfaces, environments and the geometric queries on them."""

from planner.terrain.environment import Environment, GoalRegion
from planner.terrain.surface import KINDS, Surface

__all__ = ["KINDS", "Environment", "GoalRegion", "Surface"]
