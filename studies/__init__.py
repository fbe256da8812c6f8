"""Research studies: questions about the models and their labels, answered with the library.

Run from the repository root as modules, e.g. ``python -m studies.planner_states``; each ends
with one JSON line. They are not part of the library (nothing in planner, datagen or models
imports them):

    planner_states: a model's skill on the transitions the learned planner itself queries
        (queries: recording and labelling them; query_scores: the scores).
    error_anatomy: where a model's held-out error sits (scenes, speeds, stances, ranking).
    label_sensitivity: how much a label moves when its problem moves a little.
    regression: the regressor's evaluation protocol, learning curve, recipes and seed
        ensembles.
"""
