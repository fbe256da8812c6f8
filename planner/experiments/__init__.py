"""The paper's experiments from commands (``python planner/evaluate.py experiment=<name>``).

Modules:
    trial: a trial's protocol (search, confirm in the order found, optimize latest to first).
    records: one JSON record per trial, atomically written; resume reads them back.
    runner: runs the trials without a record in parallel workers, with progress lines.
    aggregate: success counts and medians with a failure counted as the budget.
    tables, plots: markdown/CSV tables and PNG plots.
    protocol: an experiment config to trials, records, table and plots.
    fig8, fig7, fig10: one module per experiment kind.
"""
