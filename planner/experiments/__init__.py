"""The paper's experiments from commands (``python planner/evaluate.py experiment=<name>``).

Modules:
    trial: a trial's protocol (search, confirm in the order found, optimize latest to first).
    mip_arm: a trial of Fig. 7's mixed-integer arm.
    records: one JSON record per trial, atomically written; resume reads them back.
    runner: runs the trials without a record in parallel workers, with progress lines.
    aggregate: success counts and medians with a failure counted as the budget.
    configs: composing conf/ from code; an experiment's seeds.
    protocol: an experiment config to trials, records, table and plots.
    fig8, fig7, fig10: one module per experiment kind.

Tables and plots are written with :mod:`planner.tables` and :mod:`planner.plots`.
"""
