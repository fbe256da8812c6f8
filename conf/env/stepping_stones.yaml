_target_: planner.scenes.make_scene
name: stepping_stones
# scene seed: the top-level seed unless overridden (env.seed=...)
seed: ${oc.select:seed,0}
# stones, alternately right and left of the centre line; (lo, hi) ranges drawn per stone [m]
stones: 13
length: [0.26, 0.30]
width: [0.22, 0.26]
# along-x gap between consecutive stones and the gap between the stones and the centre line [m]
gap: [0.01, 0.02]
lateral_gap: [0.01, 0.02]
# each stone raised by up to +/- this [m] and tilted about x and y within +/- this [deg]
height: 0.03
max_tilt_deg: 10.0
