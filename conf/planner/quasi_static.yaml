# Baseline quasi-static planner (paper section VIII): a transition is feasible when it can be
# walked statically with the optimizer's contact and reach model (planner/oracles/quasi_static.py,
# docs/quasi_static.md): the CoM held still over the stance kept during the move, balanced by one
# LP with the optimizer's friction pyramid, CoP and torsion limits, within reach of the contacts
# before and after the move. No dynamics cost; CoM velocity zero. The contact parameters
# (cop_margin, torsion_factor, final CoM box) come from the optimizer's config.
defaults:
  - search
  - _self_

name: quasi_static
oracle:
  _target_: planner.oracles.make_oracle
  kind: quasi_static
  # largest LP slack of a balanced stance [body weights, m]
  tol: 1.0e-7
  # shares s of the torsion's lever-term bound charged to the tangential force (1) or to the CoP
  # offset (0): |m_z| + s (h_x |F_y| + h_y |F_x|) + (1 - s) a (|p_x| + |p_y|) <= ct F_z; each is
  # a sound inner model; a stance one refuses is tried with the next (0: slopes, 1: one foot)
  lever_shares: [0.0, 1.0]
  # also require the optimizer's final CoM box (final_com_lo/hi) at touchdown
  com_box: true
  # largest reach-ball violation of a returned CoM [m] (the balls are refined by cutting planes)
  reach_tol: 1.0e-6
  # cutting-plane rounds; a CoM still outside a reach ball after them is refused
  max_cut_rounds: 12
