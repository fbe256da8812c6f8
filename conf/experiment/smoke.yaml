# @package _global_
# A tiny fig8-kind run for tests and a first look: rubble_field, 2 seeds, both planners, a search
# bound by expansions (machine-independent, so the records are reproducible).
name: smoke
kind: fig8
scenes: [rubble_field]
planners: [quasi_static, learned]
seeds: 2
time_limit: 60
max_expansions: 40
