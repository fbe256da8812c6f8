# @package _global_
# Fig. 10: predicted against actual whole-sequence objectives over fig8's records (both scenes;
# run experiment=fig8 first, no trial is rerun), a Huber fit, Pearson and Spearman coefficients.
name: fig10
kind: fig10
source: fig8
planners: [learned]
